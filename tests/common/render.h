// Rendering helpers for tests: load a scene file with -D style defines the way the command line
// does (-i, default integrator) and render it in process with a given integrator, spp, seed and
// thread count. Tests that include this link lightpath-app-lib and lightpath-metrics.
//
// Every render of a test goes through renderExpectingValidSamples(), which fails the test when a
// sample was invalid: the film drops NaN, Inf and negative values, so the image never shows them
// and only the render's counter does.
#pragma once
#include "app/overrides.h"
#include "common/paths.h"
#include "core/image/image.h"
#include "core/render/renderer.h"
#include "core/scene/builder.h"
#include "metrics/compare.h"
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <tbb/global_control.h>

namespace lptest {

struct RenderRequest {
  std::string scene;
  std::string integrator;  // empty: the scene's
  lp::Defines defines;
  uint32_t spp = 16;
  uint64_t seed = 0;
  int threads = 2;
  std::vector<std::pair<std::string, std::string>> params;  // the integrator's, as -P sets them
};

// lp::render, and a (non-fatal) test failure naming `what` if any sample was NaN, Inf or negative.
// The one test that wants invalid samples (an emitter radiance that overflows to Inf,
// tests/unit/render/invalid_samples_test.cpp) calls lp::render itself.
inline lp::RenderResult renderExpectingValidSamples(lp::Scene& scene, const lp::RenderOptions& options,
                                                    const std::string& what) {
  lp::RenderResult result = lp::render(scene, options);
  EXPECT_EQ(result.counters.invalidSamples, 0u)
      << what << ": " << result.counters.invalidSamples << " of "
      << result.counters.samples + result.counters.splats + result.counters.invalidSamples
      << " values were NaN, Inf or negative (dropped before the film)";
  return result;
}

// The scene of `r`, loaded as the command line would, with `r`'s spp (not yet seeded).
inline std::shared_ptr<lp::Scene> loadRequestScene(const RenderRequest& r) {
  lp::XmlNodePtr root = lp::parseSceneFile(r.scene, r.defines);
  lp::app::overrideIntegrator(*root, r.integrator);
  lp::app::addDefaultIntegrator(*root);
  for (const auto& [name, value] : r.params) lp::app::setIntegratorParameter(*root, name, value);
  std::shared_ptr<lp::Scene> scene = lp::buildScene(root);
  scene->sensor().sampler().setSampleCount(int(r.spp));
  return scene;
}

// Independent renders of one loaded scene, one per seed (the scene is loaded once).
inline std::vector<lp::RenderResult> renderSeeds(const RenderRequest& r, const std::vector<uint64_t>& seeds) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(r.threads));
  std::shared_ptr<lp::Scene> scene = loadRequestScene(r);
  std::vector<lp::RenderResult> out;
  for (uint64_t seed : seeds) {
    scene->sensor().sampler().setSeed(seed);
    scene->sensor().sampler().setSampleCount(int(r.spp));
    lp::RenderOptions ro;
    ro.progress = false;
    out.push_back(renderExpectingValidSamples(*scene, ro, r.scene + " seed " + std::to_string(seed)));
  }
  return out;
}

inline lp::RenderResult renderScene(const RenderRequest& r) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(r.threads));
  std::shared_ptr<lp::Scene> scene = loadRequestScene(r);
  scene->sensor().sampler().setSeed(r.seed);
  lp::RenderOptions ro;
  ro.progress = false;
  return renderExpectingValidSamples(*scene, ro, r.scene + " with " + (r.integrator.empty() ? "its integrator" : r.integrator));
}

inline lp::Image renderImage(const RenderRequest& r) { return renderScene(r).image; }

// The references of ../shared/references for a bench file key (e.g. "cornell-box-bdpt-2048spp").
struct Reference {
  lp::Image full, halfA, halfB;
};
inline Reference loadReference(const std::string& name) {
  const std::string base = sharedDir() + "/references/" + name;
  return Reference{lp::readImage(base + ".exr"), lp::readImage(base + "-halfA.exr"), lp::readImage(base + "-halfB.exr")};
}

inline lp::BiasTestResult biasTest(const lp::Image& a1, const lp::Image& a2, const Reference& ref, double scale = 1.0) {
  lp::BiasTestOptions options;
  options.scale = scale;
  return lp::runBiasTest({{a1, "render 1"}, {a2, "render 2"}, {ref.full, "reference"}, {ref.halfA, "half A"}, {ref.halfB, "half B"}},
                         options);
}

}  // namespace lptest
