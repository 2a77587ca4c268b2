#include "options.h"
#include <boost/program_options.hpp>
#include <iostream>
#include <sstream>
#include <cmath>
#include <cstdlib>

namespace po = boost::program_options;

namespace lp::app {

namespace {
const char* usage =
    "Usage: lightpath [options] scene.xml...\n"
    "Renders Mitsuba 0.6 scene files. The image is written as a float32 OpenEXR with its settings\n"
    "in the header, plus an sRGB PNG preview beside it.\n";
}

int parseOptions(int argc, char** argv, Options& o) {
  po::options_description desc("Options");
  std::vector<std::string> defines, parameters;
  double timeLimit = 0.0, writeInterval = 0.0;
  std::string checkpoints;
  int64_t spp = -1;
  int64_t seed = -1;
  desc.add_options()
      ("help,h", "show this help")
      ("version", "print the version")
      ("output,o", po::value<std::string>(&o.output), "output file (.exr, or a folder; a .png is written beside it); default: <scene>.exr in the current folder")
      ("threads,p", po::value<int>(&o.threads), "number of render threads (default: all cores)")
      ("define,D", po::value<std::vector<std::string>>(&defines), "set a scene parameter: -D name=value (repeatable)")
      ("param,P", po::value<std::vector<std::string>>(&parameters), "set a parameter of the scene's integrator: -P name=value, e.g. -P emitterPaths=200 (repeatable)")
      ("integrator,i", po::value<std::string>(&o.integrator), "replace the scene's integrator (path, bdpt, pcbpt, ...); its parameters come from the scene or -D")
      ("inner", "render only the inner paths, s >= 2 and t >= 2 (bdpt, pcbpt: sets their 'inner' parameter)")
      ("checkpoints", po::value<std::string>(&checkpoints), "also write the image as it is after the first pass to end past each of these seconds, e.g. 5,10,20, as <output without .exr>-t<sec>.exr")
      ("strategies", "also write the integrator's per-(s,t) strategy images beside the output (bdpt: sets its 'strategies' parameter)")
      ("spp", po::value<int64_t>(&spp), "samples per pixel (overrides the sampler's sampleCount)")
      ("seed", po::value<int64_t>(&seed), "random seed (default: the sampler's seed, 0)")
      ("time-limit", po::value<double>(&timeLimit), "render whole passes until SEC seconds are spent")
      ("write-interval,r", po::value<double>(&writeInterval), "write the image every SEC seconds while rendering")
      ("quiet,q", "quiet: only warnings and errors")
      ("no-progress,z", "no progress display")
      ("strict,w", "treat warnings (e.g. unused parameters) as errors")
      ("verbose,v", "print the resolved scene configuration")
      ("list-plugins", "list the available plugins with their parameters and exit")
      ("plugin-docs", "print the plugin reference as Markdown (docs/plugins.md) and exit")
      ("check", "load the scene and report problems (including every missing plugin) without rendering");
  po::options_description hidden;
  hidden.add_options()("scene", po::value<std::vector<std::string>>(&o.scenes), "scene files");
  po::options_description all;
  all.add(desc).add(hidden);
  po::positional_options_description pos;
  pos.add("scene", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "lightpath: " << e.what() << "\n" << usage << "Try 'lightpath --help'.\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << usage << "\n" << desc << "\n";
    return 0;
  }
  if (vm.count("version")) {
    std::cout << "lightpath " << LIGHTPATH_VERSION << "\n";
    return 0;
  }
  o.quiet = vm.count("quiet") > 0;
  o.noProgress = vm.count("no-progress") > 0;
  o.warningsAreErrors = vm.count("strict") > 0;
  o.verbose = vm.count("verbose") > 0;
  o.listPlugins = vm.count("list-plugins") > 0;
  o.pluginDocs = vm.count("plugin-docs") > 0;
  o.checkOnly = vm.count("check") > 0;
  o.strategies = vm.count("strategies") > 0;
  o.inner = vm.count("inner") > 0;
  if (vm.count("checkpoints")) {
    std::stringstream list(checkpoints);
    std::string item;
    while (std::getline(list, item, ',')) {
      char* end = nullptr;
      const double t = std::strtod(item.c_str(), &end);
      if (item.empty() || *end != '\0' || !(t > 0.0) || !std::isfinite(t) ||
          (!o.checkpoints.empty() && !(t > o.checkpoints.back()))) {
        std::cerr << "lightpath: --checkpoints needs increasing positive seconds separated by commas, got \""
                  << checkpoints << "\"\n";
        return 2;
      }
      o.checkpoints.push_back(t);
    }
    if (o.checkpoints.empty() || checkpoints.back() == ',') {
      std::cerr << "lightpath: --checkpoints needs increasing positive seconds separated by commas, got \""
                << checkpoints << "\"\n";
      return 2;
    }
  }
  for (const std::string& d : parameters) {
    const size_t eq = d.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "lightpath: -P expects name=value, got \"" << d << "\"\n";
      return 2;
    }
    o.integratorParameters.emplace_back(d.substr(0, eq), d.substr(eq + 1));
  }
  for (const std::string& d : defines) {
    const size_t eq = d.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "lightpath: -D expects name=value, got \"" << d << "\"\n";
      return 2;
    }
    o.defines[d.substr(0, eq)] = d.substr(eq + 1);
  }
  if (vm.count("threads") && o.threads <= 0) {
    std::cerr << "lightpath: -p needs a positive number of threads\n";
    return 2;
  }
  if (vm.count("spp")) {
    if (spp <= 0 || spp > (int64_t(1) << 31)) {
      std::cerr << "lightpath: --spp needs a positive number\n";
      return 2;
    }
    o.spp = uint32_t(spp);
  }
  if (vm.count("seed")) {
    if (seed < 0) {
      std::cerr << "lightpath: --seed needs a non-negative integer\n";
      return 2;
    }
    o.seed = uint64_t(seed);
  }
  if (vm.count("time-limit") && !(timeLimit > 0.0 && std::isfinite(timeLimit))) {
    std::cerr << "lightpath: --time-limit needs a positive, finite number of seconds\n";
    return 2;
  }
  if (vm.count("write-interval") && !(writeInterval > 0.0 && std::isfinite(writeInterval))) {
    std::cerr << "lightpath: -r needs a positive number of seconds\n";
    return 2;
  }
  o.timeLimit = timeLimit;
  o.writeInterval = writeInterval;
  if (o.scenes.empty() && !o.listPlugins && !o.pluginDocs) {
    std::cerr << "lightpath: no scene file given\n" << usage << "Try 'lightpath --help'.\n";
    return 2;
  }
  if (o.scenes.size() > 1 && !o.output.empty()) {
    std::cerr << "lightpath: -o names one output, but " << o.scenes.size() << " scenes were given\n";
    return 2;
  }
  return -1;
}

}  // namespace lp::app
