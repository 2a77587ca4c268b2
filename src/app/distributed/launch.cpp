#include "launch.h"
#include <cstdlib>
#include <initializer_list>

namespace lp::app {

namespace {
// The first of `names` that is set, as a number; -1 when none is.
int firstNumber(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* v = std::getenv(name); v && *v) return std::atoi(v);
  return -1;
}
}  // namespace

LaunchEnvironment launchEnvironment() {
  // Open MPI's mpirun: OMPI_COMM_WORLD_*; MPICH's Hydra and Slurm's PMI-2: PMI_*; PMIx launchers
  // (Slurm --mpi=pmix, Open MPI 5): PMIX_RANK.
  const int size = firstNumber({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"});
  const int rank = firstNumber({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"});
  LaunchEnvironment e;
  e.underLauncher = size >= 0 || rank >= 0;
  e.worldSize = size > 0 ? size : 0;
  e.worldRank = rank > 0 ? rank : 0;
  return e;
}

}  // namespace lp::app
