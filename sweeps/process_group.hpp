#pragma once
// The processes a sweep is split over: one (threads only) or the ranks of an `mpirun` launch.
// MPI is initialised only when the process was started by mpirun (OMPI_COMM_WORLD_SIZE or
// PMI_SIZE set), so a plain `vmc sweep` never touches it.

#include <atomic>
#include <memory>

namespace vmc {

class ProcessGroup {
 public:
  ProcessGroup();
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  /// True on every rank when `mine` is true on every rank (a collective: all ranks must call it).
  bool allAgree(bool mine) const;
  /// Ends every rank at once with `code` (MPI_Abort); a plain exit with one process.
  [[noreturn]] void abort(int code) const;
  /// True when launched by mpirun but built without MPI: every rank would redo every point.
  static bool launchedWithoutSupport();
  bool distributed() const { return initialised_; }

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

/// A count shared by every rank of a group, for handing out work dynamically: each fetchAdd
/// returns the count before adding, to whichever rank and thread asks first. Under MPI it is one
/// long in a window on rank 0, updated with MPI_Fetch_and_op under a passive-target lock (no
/// rank has to serve it); with one process, an atomic. Construction is collective, and so is
/// destruction unless an exception is unwinding (the group is then aborted, not waited for).
class SharedCounter {
 public:
  explicit SharedCounter(const ProcessGroup& group);
  ~SharedCounter();
  SharedCounter(const SharedCounter&) = delete;
  SharedCounter& operator=(const SharedCounter&) = delete;

  /// Thread-safe.
  long fetchAdd(long increment);

 private:
  struct Window;
  std::unique_ptr<Window> window_;
  std::atomic<long> local_{0};
};

}  // namespace vmc
