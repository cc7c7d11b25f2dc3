#include "sweeps/process_group.hpp"

#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>

#ifdef VMC_WITH_MPI
#include <mpi.h>
#endif

namespace vmc {

namespace {
bool launchedByMpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }

/// One MPI call at a time from this process, whichever thread and object makes it
/// (MPI_THREAD_SERIALIZED): two counters, each with a lock of its own, let two worker threads
/// into MPI at once.
std::mutex& mpiCallLock() {
  static std::mutex lock;
  return lock;
}
}  // namespace

ProcessGroup::ProcessGroup() {
#ifdef VMC_WITH_MPI
  if (launchedByMpirun()) {
    // Worker threads take chunks from a SharedCounter: MPI calls from any thread, one at a time.
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error("this MPI library cannot be called from worker threads (MPI_THREAD_SERIALIZED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    initialised_ = true;
  }
#endif
}

ProcessGroup::~ProcessGroup() {
#ifdef VMC_WITH_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void ProcessGroup::barrier() const {
#ifdef VMC_WITH_MPI
  if (initialised_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

bool ProcessGroup::allAgree(bool mine) const {
#ifdef VMC_WITH_MPI
  if (initialised_) {
    int in = mine ? 1 : 0, all = 0;
    MPI_Allreduce(&in, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
    return all != 0;
  }
#endif
  return mine;
}

void ProcessGroup::abort(int code) const {
#ifdef VMC_WITH_MPI
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

struct SharedCounter::Window {
#ifdef VMC_WITH_MPI
  MPI_Win win = MPI_WIN_NULL;
  long* base = nullptr;
#endif
};

SharedCounter::SharedCounter(const ProcessGroup& group) {
#ifdef VMC_WITH_MPI
  if (!group.distributed()) return;
  window_ = std::make_unique<Window>();
  const MPI_Aint bytes = group.rank() == 0 ? static_cast<MPI_Aint>(sizeof(long)) : 0;
  MPI_Win_allocate(bytes, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD, &window_->base, &window_->win);
  if (group.rank() == 0) {
    MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, window_->win);
    *window_->base = 0;
    MPI_Win_unlock(0, window_->win);
  }
  MPI_Barrier(MPI_COMM_WORLD);  // zeroed before anyone adds
#else
  (void)group;
#endif
}

SharedCounter::~SharedCounter() {
#ifdef VMC_WITH_MPI
  if (window_ && std::uncaught_exceptions() == 0) MPI_Win_free(&window_->win);
#endif
}

long SharedCounter::fetchAdd(long increment) {
#ifdef VMC_WITH_MPI
  if (window_) {
    const std::lock_guard<std::mutex> serialised(mpiCallLock());
    long before = 0;
    MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, window_->win);
    MPI_Fetch_and_op(&increment, &before, MPI_LONG, 0, 0, MPI_SUM, window_->win);
    MPI_Win_unlock(0, window_->win);
    return before;
  }
#endif
  return local_.fetch_add(increment);
}

bool ProcessGroup::launchedWithoutSupport() {
#ifdef VMC_WITH_MPI
  return false;
#else
  return launchedByMpirun();
#endif
}

}  // namespace vmc
