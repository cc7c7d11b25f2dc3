#include "sweeps/process_group.hpp"

#include <cstdlib>

#ifdef VMC_WITH_MPI
#include <mpi.h>
#endif

namespace vmc {

namespace {
bool launchedByMpirun() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE"); }
}  // namespace

ProcessGroup::ProcessGroup() {
#ifdef VMC_WITH_MPI
  if (launchedByMpirun()) {
    MPI_Init(nullptr, nullptr);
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

bool ProcessGroup::launchedWithoutSupport() {
#ifdef VMC_WITH_MPI
  return false;
#else
  return launchedByMpirun();
#endif
}

}  // namespace vmc
