#pragma once
// Running a sweep: worker threads within a process, ranks across processes (MPI), results
// streamed to per-rank journals as points complete, merged into one CSV sorted by point index.
//
// Work is handed out dynamically: chunks of the missing points go to whichever thread of
// whichever rank asks next (a SharedCounter), so simulation points costing 0.1 s or 10 s keep
// every rank busy; rank 0's progress bar counts every rank's points. The final file does not
// depend on the partition (threads, ranks): rows are formatted deterministically (%.17g) and
// sorted by index. A killed sweep leaves its journals
// (`NAME.journal.RANK.STAMP` beside the CSV, each opening with the hash of the sweep's record)
// and the record itself (`NAME.journal.record`, see sweep_record.hpp). `--resume` refuses, with
// exit 2 naming what changed, journals of another spec or another vmc version, and any row whose
// parameter values are not the spec's point of that index; it keeps each complete line once and
// computes only the missing points. A failing point (an invalid parameter value) is a row with
// its message in the `error` column. Every journal write is checked; the CSV is written to a
// temporary file, synced, closed, checked and renamed into place, and only then are the journals
// removed.

#include <filesystem>
#include <string>

#include "io/output_path.hpp"
#include "sweeps/process_group.hpp"
#include "sweeps/sweep_spec.hpp"

namespace vmc {

struct SweepOptions {
  std::filesystem::path out_csv;  ///< absolute, from checkSweepOutput; its folder exists
  std::string shown;              ///< the output as the user typed it, for messages ("--out 'w.csv'")
  int threads = 1;
  bool resume = false;
  bool progress = false;  ///< a progress bar with ETA on stderr
};

struct SweepSummary {
  long points = 0, computed = 0, reused = 0, failed = 0;  ///< computed: by this rank
};

/// The CSV path checked before any work, writing nothing: resolveOutputPath's rules, plus a
/// ParameterError (exit 2) for a folder (an existing one, or a path typed with a trailing slash)
/// and for an existing file that is not a vmc sweep CSV (header `index,...,error`).
OutputPath checkSweepOutput(const std::string& typed, const std::string& option);

/// Rank 0 must hold the output's FileLock for the whole call.
SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options, const ProcessGroup& group);

}  // namespace vmc
