// Command-line options of `lightpath`, Mitsuba-style.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lp::app {

struct Options {
  std::vector<std::string> scenes;
  std::string output;                       // -o
  int threads = 0;                          // -p (0 = all cores)
  std::map<std::string, std::string> defines;  // -D name=value
  std::vector<std::pair<std::string, std::string>> integratorParameters;  // -P name=value
  std::string integrator;                   // -i
  std::optional<uint32_t> spp;              // --spp
  std::optional<uint64_t> seed;             // --seed
  double timeLimit = 0.0;                   // --time-limit
  double writeInterval = 0.0;               // -r
  bool quiet = false;                       // -q
  bool noProgress = false;                  // -z
  bool warningsAreErrors = false;           // -w
  bool verbose = false;                     // -v
  bool listPlugins = false;                 // --list-plugins
  bool pluginDocs = false;                  // --plugin-docs
  bool checkOnly = false;                   // --check: load the scene, report, render nothing
  bool strategies = false;                  // --strategies: the integrator's per-strategy images
  bool inner = false;                       // --inner: only paths with s >= 2 and t >= 2 (bdpt, pcbpt)
  std::vector<double> checkpoints;          // --checkpoints: seconds at which to keep a copy
};

// Parses argv. Returns an exit code >= 0 when the program should stop (help, version, or a
// usage error already reported), or -1 to go on.
int parseOptions(int argc, char** argv, Options& options);

}  // namespace lp::app
