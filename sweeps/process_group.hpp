#pragma once
// The processes a sweep is split over: one (threads only) or the ranks of an `mpirun` launch.
// MPI is initialised only when the process was started by mpirun (OMPI_COMM_WORLD_SIZE or
// PMI_SIZE set), so a plain `vmc sweep` never touches it.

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

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace vmc
