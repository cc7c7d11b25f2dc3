#include "cli/sweep_command.hpp"

#include <filesystem>
#include <iostream>
#include <thread>

#include <unistd.h>

#include "cli/jobs_option.hpp"
#include "models/parameter_error.hpp"
#include "plots/sweep_maps.hpp"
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
  app_->add_flag("--resume", resume_, "finish an interrupted sweep from its journals");
  app_->add_flag("--allow-large", allow_large_,
                 "allow up to " + std::to_string(kMaxSweepPointsAllowLarge) + " points (default limit " +
                     std::to_string(kMaxSweepPoints) + "; each parameter's count and samples are at most " +
                     std::to_string(kMaxSweepPoints) + ")");
  app_->add_option("--plots", plots_dir_, "write heatmaps of every output over the first two parameters to this folder");
}

int SweepCommand::run() {
  const ProcessGroup group;
  if (ProcessGroup::launchedWithoutSupport())
    throw ParameterError("mpirun", "this vmc was built without MPI: every rank would compute every point");
  const int threads = threadCount(jobs_option_, threads_);
  const SweepSpec spec = SweepSpec::load(spec_path_, allow_large_);
  if (!plots_dir_.empty() && (spec.parameters.size() < 2 || spec.parameters.front().kind == GridKind::LatinHypercube))
    throw ParameterError("plots", "maps need a grid or list sweep of at least two parameters");
  SweepOptions options;
  options.out_csv = out_csv_.empty() ? std::filesystem::path(spec_path_).stem().string() + ".csv" : out_csv_;
  options.threads = threads;
  options.resume = resume_;
  options.progress = isatty(STDERR_FILENO);
  const SweepSummary s = runSweep(spec, options, group);
  if (group.rank() == 0) {
    std::cerr << "vmc sweep: " << s.points << " points (" << s.computed << " computed by rank 0, " << s.reused
              << " from journals, " << s.failed << " failed) -> " << options.out_csv << "\n";
    if (!plots_dir_.empty()) {
      OutputDirectory out(plots_dir_);
      writeSweepMaps(out, spec, options.out_csv);
      out.commit();
      std::cerr << "vmc sweep: maps in " << out.target().string() << "\n";
    }
  }
  return 0;
}

}  // namespace vmc::cli
