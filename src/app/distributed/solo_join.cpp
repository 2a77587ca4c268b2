// The build without MPI (LIGHTPATH_MPI off, or no MPI found): every process renders alone.
#include "join.h"
#include "launch.h"
#include <stdexcept>

namespace lp::app {

bool builtWithMpi() { return false; }

Membership joinRenderGroup() {
  const LaunchEnvironment env = launchEnvironment();
  if (env.worldSize > 1)
    throw std::runtime_error("this lightpath was built without MPI (LIGHTPATH_MPI=OFF or no MPI found by cmake), "
                             "but it was started as one of " + std::to_string(env.worldSize) +
                             " ranks; each would render the whole image. Rebuild with MPI "
                             "(tools/install-deps.sh installs it) or run it without mpirun");
  return Membership();
}

}  // namespace lp::app
