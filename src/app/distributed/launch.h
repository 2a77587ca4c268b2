// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun), read from the
// environment the launchers set. A process that was not is never made an MPI process: a plain
// `lightpath scene.xml` does not initialise MPI at all (no singleton start-up, no daemon).
#pragma once

namespace lp::app {

struct LaunchEnvironment {
  bool underLauncher = false;
  int worldSize = 0;  // as the launcher states it; 0 when it does not say
  int worldRank = 0;
};

LaunchEnvironment launchEnvironment();

}  // namespace lp::app
