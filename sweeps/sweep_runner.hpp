#pragma once
// Running a sweep: worker threads within a process, ranks across processes (MPI), results
// streamed to per-rank journals as points complete, merged into one CSV sorted by point index.
//
// The final file does not depend on the partition (threads, ranks): rows are formatted
// deterministically (%.17g) and sorted by index. A killed sweep leaves its journals; `--resume`
// reads every journal, keeps each complete line once, and computes only the missing points.
// A failing point (an invalid parameter value) is a row with its message in the `error` column.

#include <string>

#include "sweeps/process_group.hpp"
#include "sweeps/sweep_spec.hpp"

namespace vmc {

struct SweepOptions {
  std::string out_csv;
  int threads = 1;
  bool resume = false;
  bool progress = false;  ///< a progress bar with ETA on stderr
};

struct SweepSummary {
  long points = 0, computed = 0, reused = 0, failed = 0;
};

SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const ProcessGroup& group);

}  // namespace vmc
