#include "cli/sweep_command.hpp"

#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include <unistd.h>

#include "cli/jobs_option.hpp"
#include "io/file_lock.hpp"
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
      std::string("Evaluate vmc analyze quantities over a grid, list or Latin-hypercube of parameters (a TOML spec, see "
      "configs/sweep-*.toml). Threads with -j; ranks with `mpirun -np K vmc sweep SPEC`: the CSV is the same "
      "whatever the partition. A killed sweep continues with --resume. Limits: at most ") +
      std::to_string(kMaxSweepPoints) + " points (each parameter's count, samples, and their product; --allow-large: " +
      std::to_string(kMaxSweepPointsAllowLarge) + ").");
  app_->add_option("spec", spec_path_, "sweep spec (TOML)")->required()->check(CLI::ExistingFile);
  app_->add_option("--out", out_csv_, "result CSV (default: SPEC's name with .csv, in the current folder)");
  jobs_option_ = app_->add_option("-j,--jobs", threads_, "worker threads per process, 1 to " + std::to_string(kMaxThreads) + " (default: all cores)");
  app_->add_flag("--resume", resume_, "finish an interrupted sweep from its journals (refused if the spec changed)");
  app_->add_flag("--allow-large", allow_large_,
                 "allow up to " + std::to_string(kMaxSweepPointsAllowLarge) + " points (default limit " +
                     std::to_string(kMaxSweepPoints) + "; each parameter's count and samples are at most " +
                     std::to_string(kMaxSweepPoints) + ")");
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
  if (app_->count("--report")) checkReportTarget("--report", report_);
  const ProcessGroup group;
  if (ProcessGroup::launchedWithoutSupport())
    throw ParameterError("mpirun", "this vmc was built without MPI: every rank would compute every point");
  const int threads = threadCount(jobs_option_, threads_);
  const SweepSpec spec = SweepSpec::load(spec_path_, allow_large_);
  if (app_->count("--plots") && (spec.parameters.size() < 2 || spec.parameters.front().kind == GridKind::LatinHypercube))
    throw ParameterError("plots", "maps need a grid or list sweep of at least two parameters");
  const bool out_given = app_->count("--out") > 0;
  const std::string typed = out_given ? out_csv_ : std::filesystem::path(spec_path_).stem().string() + ".csv";
  const OutputPath csv = checkSweepOutput(typed, out_given ? "--out" : "--out (default)");
  // Before any point is computed rank 0 takes the CSV's lock (held to the end) and the maps'
  // folder; every rank learns whether it could, so none is left waiting for the others.
  std::optional<FileLock> lock;
  std::optional<OutputDirectory> maps, scratch;  // --plots, or for --report alone a scratch folder
  std::exception_ptr refused;
  if (group.rank() == 0) try {
      createParentFolders(csv);
      lock.emplace(csv.absolute, csv.shown);
      if (app_->count("--plots")) maps.emplace(plots_dir_, "--plots");
      else if (!report_.empty()) scratch.emplace(reportScratchPath("sweep"), "--report");
    } catch (...) {
      refused = std::current_exception();
    }
  if (!group.allAgree(!refused)) {
    if (refused) std::rethrow_exception(refused);
    return 2;  // rank 0 says why
  }
  SweepOptions options;
  options.out_csv = csv.absolute;
  options.shown = csv.shown;
  options.threads = threads;
  options.resume = resume_;
  options.progress = isatty(STDERR_FILENO);
  SweepSummary s;
  try {
    s = runSweep(spec, options, group);
  } catch (const ParameterError&) {
    throw;  // every rank finds the same fault in the same files, before any barrier it would leave
  } catch (const std::exception& e) {
    if (group.size() > 1) {  // one rank's failure (a full disk): the others must not wait for it
      std::cerr << "vmc sweep (rank " << group.rank() << "): error: " << e.what() << "\n";
      group.abort(1);
    }
    throw;
  }
  if (group.rank() == 0) {
    std::cerr << "vmc sweep: " << s.points << " points (" << s.computed << " computed by rank 0, " << s.reused
              << " from journals, " << s.failed << " failed) -> " << typed << "\n";
    std::optional<SweepGrid> grid;  // read once for the summary and the maps
    std::vector<std::string> summary;
    if (mappable(spec)) grid = readSweepGrid(spec, csv.absolute.string()), summary = sweepSummary(*grid);
    for (const std::string& line : summary) std::cerr << "vmc sweep: " << line << "\n";
    if (OutputDirectory* folder = maps ? &*maps : scratch ? &*scratch : nullptr) {
      if (grid)
        for (const std::string& note : writeSweepMaps(*folder, *grid)) std::cerr << "vmc sweep: " << note << "\n";
      std::filesystem::copy_file(csv.absolute, folder->file("sweep.csv"));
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
      folder->writeFile("sweep.json", j.dump(2) + "\n");
      folder->commit();
      if (maps) std::cerr << "vmc sweep: maps in " << maps->target().string() << "\n";
      if (!report_.empty()) finishReport("sweep", *folder, report_, scratch.has_value());
    }
  }
  return 0;
}

}  // namespace vmc::cli
