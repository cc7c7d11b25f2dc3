#include "cli/sweep_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <unistd.h>

#include "models/parameter_error.hpp"
#include "cli/report_command.hpp"
#include "plots/sweep_grid.hpp"
#include "plots/sweep_maps.hpp"
#include "reports/run_metadata.hpp"
#include "reports/sweep_summary.hpp"
#include "sweeps/sweep_runner.hpp"

namespace vmc::cli {

SweepCommand::SweepCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "sweep",
      "Evaluate vmc analyze quantities over a grid, list or Latin-hypercube of parameters (a TOML spec, see "
      "configs/sweep-*.toml). Threads with -j; ranks with `mpirun -np K vmc sweep SPEC`: the CSV is the same "
      "whatever the partition. A killed sweep continues with --resume.");
  app_->add_option("spec", spec_path_, "sweep spec (TOML)")->required()->check(CLI::ExistingFile);
  app_->add_option("--out", out_csv_, "result CSV (default: SPEC's name with .csv, in the current folder)");
  app_->add_option("-j,--jobs", threads_, "worker threads per process (default: all cores)");
  app_->add_flag("--resume", resume_, "finish an interrupted sweep from its journals");
  app_->add_option("--plots", plots_dir_, "write maps of every output over the first two parameters to this folder");
  app_->add_option("--report", report_, "write one self-contained HTML page of this sweep (see vmc report)");
}

namespace {

const char* gridName(GridKind k) {
  switch (k) {
    case GridKind::Linear: return "linear";
    case GridKind::Log: return "log";
    case GridKind::List: return "list";
    case GridKind::LatinHypercube: return "lhs";
  }
  return "?";
}

bool mappable(const SweepSpec& spec) {
  return spec.parameters.size() >= 2 && spec.parameters.front().kind != GridKind::LatinHypercube;
}

}  // namespace

int SweepCommand::run() {
  if (!report_.empty()) checkReportTarget("--report", report_);
  const ProcessGroup group;
  if (ProcessGroup::launchedWithoutSupport())
    throw ParameterError("mpirun", "this vmc was built without MPI: every rank would compute every point");
  const SweepSpec spec = SweepSpec::load(spec_path_);
  if (!plots_dir_.empty() && (spec.parameters.size() < 2 || spec.parameters.front().kind == GridKind::LatinHypercube))
    throw ParameterError("plots", "maps need a grid or list sweep of at least two parameters");
  SweepOptions options;
  options.out_csv = out_csv_.empty() ? std::filesystem::path(spec_path_).stem().string() + ".csv" : out_csv_;
  options.threads = threads_ > 0 ? threads_ : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.resume = resume_;
  options.progress = isatty(STDERR_FILENO);
  const SweepSummary s = runSweep(spec, options, group);
  if (group.rank() == 0) {
    std::cerr << "vmc sweep: " << s.points << " points (" << s.computed << " computed by rank 0, " << s.reused
              << " from journals, " << s.failed << " failed) -> " << options.out_csv << "\n";
    std::vector<std::string> summary;
    if (mappable(spec)) summary = sweepSummary(readSweepGrid(spec, options.out_csv));
    for (const std::string& line : summary) std::cerr << "vmc sweep: " << line << "\n";
    const std::filesystem::path folder = plots_dir_.empty() && !report_.empty() ? scratchOutputFolder("sweep") : std::filesystem::path(plots_dir_);
    if (!folder.empty()) {
      OutputDirectory out(folder);
      if (mappable(spec)) writeSweepMaps(out, spec, options.out_csv);
      std::filesystem::copy_file(options.out_csv, out.file("sweep.csv"));
      nlohmann::json parameters = nlohmann::json::array();
      for (const SweepParameter& p : spec.parameters) {
        QuantityLabel q = quantityLabel(p.name);
        if (q.unit.empty()) q.unit = spec.job->parameterUnit(p.name);
        parameters.push_back({{"name", p.name}, {"grid", gridName(p.kind)}, {"unit", q.unit}});
      }
      const nlohmann::json j = {{"run", runJson(command_line_)}, {"spec", spec_path_}, {"job", spec.job->description()},
                                {"csv", "sweep.csv"}, {"points", s.points}, {"failed", s.failed},
                                {"parameters", parameters}, {"outputs", mappable(spec) ? spec.outputs : std::vector<std::string>{}},
                                {"summary", summary}};
      std::ofstream(out.file("sweep.json")) << j.dump(2) << "\n";
      out.commit();
      if (!plots_dir_.empty()) std::cerr << "vmc sweep: maps in " << out.target().string() << "\n";
    }
    if (!report_.empty()) {
      writeReport("sweep", {folder}, report_);
      if (plots_dir_.empty()) std::filesystem::remove_all(folder);
    }
  }
  return 0;
}

}  // namespace vmc::cli
