// The build without MPI (LIGHTPATH_MPI off, or no MPI found): every process renders alone.
#include "join.h"
#include "launch.h"
#include <stdexcept>

namespace lp::app {

Membership joinRenderGroup() {
  const LaunchEnvironment env = launchEnvironment();
  // A launcher that names no world size (PMIx) still names ranks: any rank but 0 means several.
  if (env.worldSize > 1 || env.worldRank > 0)
    throw std::runtime_error("this lightpath was built without MPI (LIGHTPATH_MPI=OFF or no MPI found by cmake), "
                             "but it was started as one of " +
                             (env.worldSize > 1 ? std::to_string(env.worldSize) : std::string("several")) +
                             " ranks; each would render the whole image. Rebuild with MPI "
                             "(tools/install-deps.sh installs it) or run it without mpirun");
  return Membership();
}

}  // namespace lp::app
