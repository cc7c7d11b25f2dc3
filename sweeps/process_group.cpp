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

bool ProcessGroup::launchedWithoutSupport() {
#ifdef VMC_WITH_MPI
  return false;
#else
  return launchedByMpirun();
#endif
}

}  // namespace vmc
