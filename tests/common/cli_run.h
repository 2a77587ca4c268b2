// Runs the lightpath binary as a user would, for the command-line tests.
#pragma once
#include "common/paths.h"
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace lptest {

struct CliRun {
  int exitCode = -1;
  bool crashed = false;  // ended by a signal
  std::string output;    // stdout and stderr
};

// A shell command line (a launcher around lightpath, ...), its stdout and stderr together.
inline CliRun runLightpathCommand(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.crashed = WIFSIGNALED(status);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `lightpath <args>` through the shell (args are quoted by the caller where needed), in the
// folder `workdir` when one is given.
inline CliRun runLightpath(const std::string& args, const std::string& workdir = "") {
  return runLightpathCommand((workdir.empty() ? "" : "cd '" + workdir + "' && ") + lightpathExe() + " " + args);
}

}  // namespace lptest
