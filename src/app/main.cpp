// lightpath: the command-line renderer.
#include "distributed/agreement.h"
#include "distributed/join.h"
#include "distributed/launch.h"
#include "options.h"
#include "outputs.h"
#include "overrides.h"
#include "core/error.h"
#include "core/image/image.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include "core/render/renderer.h"
#include "core/scene/builder.h"
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <tbb/global_control.h>
#include <tbb/info.h>

namespace fs = std::filesystem;
using namespace lp;

namespace {

// 128 + the signal that interrupted the render, as a shell reports it (SIGINT by default).
int interruptExitCode() { return 128 + (interruptSignal() != 0 ? interruptSignal() : 2); }

const auto processStart = std::chrono::steady_clock::now();

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Where one scene's load time went (docs/performance.md).
struct LoadTimes {
  double parse = 0.0;  // XML, includes and defines
  BuildReport build;   // objects (meshes, images, plugins) and the acceleration structure
  double accel = 0.0;
  double sinceProcessStart = 0.0;  // when the render began
};

std::string isoTime() {
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// "a, b, c" of one figure of every rank.
template <class F>
std::string perRank(const RenderResult& r, F figure) {
  std::ostringstream os;
  for (size_t i = 0; i < r.ranks.size(); ++i) os << (i ? ", " : "") << figure(r.ranks[i]);
  return os.str();
}

void printStatistics(const RenderResult& r, const Image& img, const Integrator& integrator, const LoadTimes& load) {
  const double s = std::max(r.seconds, 1e-9);
  const uint64_t pixels = uint64_t(img.width) * img.height;
  bool sameThreads = true;
  for (const RankShare& share : r.ranks) sameThreads = sameThreads && share.threads == r.ranks[0].threads;
  std::ostringstream os;
  os << "Statistics:\n"
     << "  scene load          " << load.parse + load.build.seconds << " s (parse " << load.parse << ", objects "
     << load.build.seconds - load.accel << (load.build.parallel ? " in parallel" : " one after another")
     << ", acceleration " << load.accel << "); the render began " << load.sinceProcessStart
     << " s after the process started\n"
     << "  passes (spp)        " << r.passes << (r.interrupted ? " (interrupted)" : "") << "\n"
     << "  ranks x threads     " << r.ranks.size() << " x "
     << (sameThreads ? std::to_string(r.ranks[0].threads) : "(" + perRank(r, [](const RankShare& x) { return x.threads; }) + ")")
     << "\n"
     << "  passes per rank     " << perRank(r, [](const RankShare& x) { return x.passes; }) << "\n"
     << "  reduction time      " << r.reductionSeconds << " s adding the passes at rank 0 ("
     << double(r.passFilmBytes) / 1e6 << " MB per pass); exchanges per rank "
     << perRank(r, [](const RankShare& x) { return x.exchangeSeconds; }) << " s\n"
     << "  render time         " << r.seconds << " s\n"
     << "  camera samples      " << pixels * r.passes << " (" << double(pixels * r.passes) / s << " /s)\n"
     << "  rays                " << r.counters.rays << " closest-hit, " << r.counters.shadowRays << " shadow ("
     << double(r.counters.rays + r.counters.shadowRays) / s / 1e6 << " M/s)\n"
     << "  light-image splats  " << r.counters.splats << "\n"
     << "  invalid samples     " << r.counters.invalidSamples << " (NaN, Inf or negative; dropped)\n";
  for (const auto& [name, value] : integrator.statistics()) {
    std::string label = name;
    label.resize(std::max<size_t>(label.size() + 1, 20), ' ');
    os << "  " << label << value << "\n";
  }
  std::cerr << os.str();
}

// The extra images (per-strategy images) of every rank summed at rank 0: each rank's hold its
// own passes, normalised by the passes of the whole image. (They are sums over the render
// threads' buffers, so they are not bit-exact across thread counts either; the image is.)
void sumOverRanks(RenderGroup& group, std::vector<std::pair<std::string, Image>>& images) {
  if (group.size() == 1) return;
  for (auto& [name, img] : images) {
    std::vector<double> sum(img.pixels.begin(), img.pixels.end());
    group.sumAtRoot(sum);
    for (size_t i = 0; i < sum.size(); ++i) img.pixels[i] = float(sum[i]);
  }
}

// Parses and builds the scene as the options ask; only rank 0 checks the outputs (it alone
// writes them). Returns an exit code, the messages of a failure in `report`.
int loadScene(const std::string& path, const app::Options& o, const app::OutputPaths& out, bool checkOutputs,
              std::ostream& report, std::shared_ptr<Scene>& scene, LoadTimes& times) {
  const auto parseStart = std::chrono::steady_clock::now();
  XmlNodePtr root = parseSceneFile(path, o.defines);
  times.parse = secondsSince(parseStart);
  app::overrideIntegrator(*root, o.integrator);
  if (o.strategies) app::setIntegratorSwitch(*root, "strategies");
  if (o.inner) app::setIntegratorSwitch(*root, "inner");
  for (const auto& [name, value] : o.integratorParameters) app::setIntegratorParameter(*root, name, value);
  const std::vector<LoadError> missing = missingPlugins(*root);
  if (!missing.empty()) {
    for (const auto& e : missing) report << e.describe() << "\n";
    report << "lightpath: " << missing.size() << " plugin(s) missing for " << path << "\n";
    return 1;
  }
  // Before the scene is built and rendered: a render must not be lost to an output that
  // cannot be written, and must never overwrite a file the scene reads.
  if (!o.checkOnly && checkOutputs) app::checkOutputs(out, *root);
  app::addDefaultIntegrator(*root);
  if (o.checkOnly) {
    // --check reports every problem it can find, not only the first (builder.h).
    std::vector<LoadError> errors;
    scene = buildSceneReportingAll(root, errors);
    if (!errors.empty()) {
      for (const auto& e : errors) report << e.describe() << "\n";
      report << "lightpath: " << errors.size() << " problem(s) in " << path << "\n";
      return 1;
    }
  } else {
    scene = buildScene(root, &times.build);
    times.accel = scene->accelBuildSeconds();
  }
  Sampler& sampler = scene->sensor().sampler();
  if (o.seed) sampler.setSeed(*o.seed);
  if (o.spp) sampler.setSampleCount(int(*o.spp));
  return 0;
}

// Renders one scene on every rank of `group` (the process alone without mpirun); rank 0 writes
// the files and prints. `err`: this rank's own stderr (the other ranks' std::cerr is silent).
int renderScene(RenderGroup& group, std::ostream& err, const std::string& path, const app::Options& o,
                const app::OutputPaths& out) {
  const bool root = group.rank() == 0;
  std::shared_ptr<Scene> scene;
  LoadTimes loadTimes;
  // Every rank loads the scene itself; one that cannot stops them all, with one message.
  const int loaded = app::runOnEveryRank(
      group, err, [&](std::ostream& report) { return loadScene(path, o, out, root, report, scene, loadTimes); });
  if (loaded != 0) return loaded;
  Sampler& sampler = scene->sensor().sampler();
  if (o.verbose) std::cerr << scene->toString();
  if (o.checkOnly) {
    if (!o.quiet) std::cerr << path << ": OK (" << scene->shapes().size() << " shapes, " << scene->emitters().size()
                            << " emitters, integrator " << scene->integrator().toString() << ")\n";
    return 0;
  }
  const std::string& exrPath = out.exr;
  const std::string& pngPath = out.png;

  RenderOptions ro;
  ro.timeLimit = o.timeLimit;
  ro.stopAtSampleCount = o.spp.has_value();
  ro.progress = !o.quiet && !o.noProgress;
  ro.writeInterval = o.writeInterval;
  ro.group = &group;

  auto metadata = [&](uint32_t passes, double seconds, const RenderResult* r) {
    ImageMetadata md{{"lightpath.version", LIGHTPATH_VERSION},
                     {"lightpath.scene", path},
                     {"lightpath.integrator", scene->integrator().toString()},
                     {"lightpath.spp", std::to_string(passes)},
                     {"lightpath.seed", std::to_string(sampler.seed())},
                     {"lightpath.sampler", sampler.toString()},
                     {"lightpath.renderTime", std::to_string(seconds)},
                     {"lightpath.ranks", std::to_string(group.size())},
                     {"lightpath.date", isoTime()}};
    for (const auto& [k, v] : scene->integrator().parameters()) md.emplace_back("lightpath.integrator." + k, v);
    for (const auto& [k, v] : o.defines) md.emplace_back("lightpath.define." + k, v);
    if (r) {
      md.emplace_back("lightpath.invalidSamples", std::to_string(r->counters.invalidSamples));
      md.emplace_back("lightpath.interrupted", r->interrupted ? "true" : "false");
      for (const auto& [k, v] : scene->integrator().statistics()) md.emplace_back("lightpath.stats." + k, v);
    }
    return md;
  };
  ro.onIntermediate = [&](const Image& img, uint32_t passes, double seconds) {
    writeEXR(exrPath, img, metadata(passes, seconds, nullptr));
    writePNG(pngPath, img);
  };
  ro.checkpoints = o.checkpoints;
  ro.onCheckpoint = [&](const Image& img, uint32_t passes, double seconds, size_t i) {
    std::ostringstream name;
    name << fs::path(exrPath).replace_extension("").string() << "-t" << o.checkpoints[i] << ".exr";
    writeEXR(name.str(), img, metadata(passes, seconds, nullptr));
  };
  if (!o.quiet) std::cerr << "Rendering " << path << " with " << scene->integrator().toString() << "\n";
  loadTimes.sinceProcessStart = secondsSince(processStart);
  RenderResult r = render(*scene, ro);
  if (r.passes == 0) {
    // Interrupted before one whole pass: there is no image, and an existing file stays as it is.
    std::cerr << "lightpath: interrupted before the first pass finished; nothing was written\n";
    return interruptExitCode();
  }
  std::vector<std::pair<std::string, Image>> extras = scene->integrator().extraImages(r.passes);
  sumOverRanks(group, extras);
  // Rank 0 writes; the others wait to learn whether it could, before any of them goes on to
  // the next scene of the command line.
  const int written = app::runOnEveryRank(group, err, [&](std::ostream&) {
    if (!root) return 0;
    writeEXR(exrPath, r.image, metadata(r.passes, r.seconds, &r));
    writePNG(pngPath, r.image);
    for (const auto& [name, img] : extras) {
      const std::string extra = fs::path(exrPath).replace_extension("").string() + "-" + name + ".exr";
      writeEXR(extra, img, metadata(r.passes, r.seconds, &r));
    }
    return 0;
  });
  if (written != 0) return written;
  if (!o.quiet) {
    printStatistics(r, r.image, scene->integrator(), loadTimes);
    std::cerr << "Wrote " << exrPath << " and " << pngPath << "\n";
  }
  if (r.interrupted) {
    std::cerr << "lightpath: interrupted after " << r.passes << " passes; the partial image was written\n";
    return interruptExitCode();
  }
  return 0;
}

// Markdown reference of every plugin, generated from the descriptions the plugins export
// (docs/plugins.md is this output; a test keeps it up to date).
void pluginDocs() {
  std::cout << "# Plugins\n\nGenerated by `lightpath --plugin-docs` from the plugins' own descriptions; do not edit.\n"
               "Each entry: summary, then `- parameter (type, default): meaning`.\n";
  for (ObjectKind kind : {ObjectKind::Integrator, ObjectKind::BSDF, ObjectKind::Shape, ObjectKind::Emitter,
                          ObjectKind::Texture, ObjectKind::Sensor, ObjectKind::Film, ObjectKind::RFilter, ObjectKind::Sampler}) {
    std::cout << "\n## " << kindName(kind) << "\n";
    for (const auto& info : PluginRegistry::instance().describe(kind)) {
      std::string desc = info.description;
      const size_t nl = desc.find('\n');
      std::cout << "\n### `" << info.name << "`" << (info.path.empty() ? "" : " (plugin)") << "\n\n"
                << desc.substr(0, nl) << "\n";
      if (nl != std::string::npos) std::cout << "\n" << desc.substr(nl + 1) << "\n";
    }
  }
}

void listPlugins() {
  for (ObjectKind kind : {ObjectKind::Integrator, ObjectKind::BSDF, ObjectKind::Shape, ObjectKind::Emitter,
                          ObjectKind::Texture, ObjectKind::Sensor, ObjectKind::Film, ObjectKind::RFilter, ObjectKind::Sampler}) {
    std::cout << kindName(kind) << ":\n";
    for (const auto& info : PluginRegistry::instance().describe(kind)) {
      std::string desc = info.description;
      for (size_t p = 0; (p = desc.find('\n', p)) != std::string::npos; p += 7) desc.replace(p, 1, "\n      ");
      std::cout << "  " << info.name << ": " << desc << "\n";
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Joined before anything is printed, so that the other ranks' output can be silenced: under
  // mpirun, rank 0 alone prints (usage errors, warnings, progress, statistics) and writes.
  app::Membership membership;
  try {
    membership = app::joinRenderGroup();
  } catch (const std::exception& e) {
    if (app::launchEnvironment().worldRank == 0) std::cerr << "lightpath: " << e.what() << "\n";
    return 1;
  }
  RenderGroup& group = membership.group();
  std::ostream rankErr(std::cerr.rdbuf());  // this rank's own stderr, for a report only it can give
  if (group.rank() != 0) {
    std::cout.rdbuf(nullptr);
    std::cerr.rdbuf(nullptr);
  }
  app::Options o;
  const int rc = app::parseOptions(argc, argv, o);
  if (rc >= 0) return rc;
  logConfig().warningsAreErrors = o.warningsAreErrors;
  logConfig().level = o.quiet ? LogLevel::Warn : (o.verbose ? LogLevel::Debug : LogLevel::Info);
  const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, size_t(threads));
  try {
    if (o.listPlugins) {
      listPlugins();
      return 0;
    }
    if (o.pluginDocs) {
      pluginDocs();
      return 0;
    }
    installInterruptHandler();
    std::vector<app::OutputPaths> outputs;
    const int named = app::runOnEveryRank(group, rankErr, [&](std::ostream&) {
      for (const std::string& scene : o.scenes) outputs.push_back(app::outputPathsFor(scene, o.output));
      app::checkDistinct(o.scenes, outputs);
      return 0;
    });
    if (named != 0) return named;
    for (size_t i = 0; i < o.scenes.size(); ++i) {
      const int r = renderScene(group, rankErr, o.scenes[i], o, outputs[i]);
      if (r != 0) return r;
    }
  } catch (const std::exception& e) {
    // Every step whose failure can differ between ranks is agreed on (runOnEveryRank), so only
    // an error inside the render gets here (an intermediate image that cannot be written, ...).
    if (group.size() == 1) return app::reportFailure(e, std::cerr);
    // The other ranks may be waiting for this one in an exchange: nothing but an abort ends them.
    rankErr << "lightpath: " << group.describeRank() << ":\n";
    group.abortAll(app::reportFailure(e, rankErr));
  }
  return 0;
}
