// lightpath: the command-line renderer.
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

std::string isoTime() {
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void printStatistics(const RenderResult& r, const Image& img, const Integrator& integrator) {
  const double s = std::max(r.seconds, 1e-9);
  const uint64_t pixels = uint64_t(img.width) * img.height;
  std::ostringstream os;
  os << "Statistics:\n"
     << "  passes (spp)        " << r.passes << (r.interrupted ? " (interrupted)" : "") << "\n"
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

int renderScene(const std::string& path, const app::Options& o, const app::OutputPaths& out) {
  XmlNodePtr root = parseSceneFile(path, o.defines);
  app::overrideIntegrator(*root, o.integrator);
  if (o.strategies) app::setIntegratorSwitch(*root, "strategies");
  if (o.inner) app::setIntegratorSwitch(*root, "inner");
  for (const auto& [name, value] : o.integratorParameters) app::setIntegratorParameter(*root, name, value);
  const std::vector<LoadError> missing = missingPlugins(*root);
  if (!missing.empty()) {
    for (const auto& e : missing) std::cerr << e.describe() << "\n";
    std::cerr << "lightpath: " << missing.size() << " plugin(s) missing for " << path << "\n";
    return 1;
  }
  // Before the scene is built and rendered: a render must not be lost to an output that
  // cannot be written, and must never overwrite a file the scene reads.
  if (!o.checkOnly) app::checkOutputs(out, *root);
  app::addDefaultIntegrator(*root);
  std::shared_ptr<Scene> scene;
  if (o.checkOnly) {
    // --check reports every problem it can find, not only the first (builder.h).
    std::vector<LoadError> errors;
    scene = buildSceneReportingAll(root, errors);
    if (!errors.empty()) {
      for (const auto& e : errors) std::cerr << e.describe() << "\n";
      std::cerr << "lightpath: " << errors.size() << " problem(s) in " << path << "\n";
      return 1;
    }
  } else {
    scene = buildScene(root);
  }
  Sampler& sampler = scene->sensor().sampler();
  if (o.seed) sampler.setSeed(*o.seed);
  if (o.spp) sampler.setSampleCount(int(*o.spp));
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

  auto metadata = [&](uint32_t passes, double seconds, const RenderResult* r) {
    ImageMetadata md{{"lightpath.version", LIGHTPATH_VERSION},
                     {"lightpath.scene", path},
                     {"lightpath.integrator", scene->integrator().toString()},
                     {"lightpath.spp", std::to_string(passes)},
                     {"lightpath.seed", std::to_string(sampler.seed())},
                     {"lightpath.sampler", sampler.toString()},
                     {"lightpath.renderTime", std::to_string(seconds)},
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
  RenderResult r = render(*scene, ro);
  if (r.passes == 0) {
    // Interrupted before one whole pass: there is no image, and an existing file stays as it is.
    std::cerr << "lightpath: interrupted before the first pass finished; nothing was written\n";
    return interruptExitCode();
  }
  writeEXR(exrPath, r.image, metadata(r.passes, r.seconds, &r));
  writePNG(pngPath, r.image);
  for (const auto& [name, img] : scene->integrator().extraImages(r.passes)) {
    const std::string extra = fs::path(exrPath).replace_extension("").string() + "-" + name + ".exr";
    writeEXR(extra, img, metadata(r.passes, r.seconds, &r));
  }
  if (!o.quiet) {
    printStatistics(r, r.image, scene->integrator());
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
    for (const std::string& scene : o.scenes) outputs.push_back(app::outputPathsFor(scene, o.output));
    app::checkDistinct(o.scenes, outputs);
    for (size_t i = 0; i < o.scenes.size(); ++i) {
      const int r = renderScene(o.scenes[i], o, outputs[i]);
      if (r != 0) return r;
    }
  } catch (const Interrupted& e) {
    std::cerr << "lightpath: " << e.what() << "; nothing was written\n";
    return interruptExitCode();
  } catch (const LoadError& e) {
    std::cerr << e.describe() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "lightpath: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
