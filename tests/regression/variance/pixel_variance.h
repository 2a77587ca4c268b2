// Per-pixel variance of a renderer at a fixed sample count, estimated from two renders that
// differ only in their seed: per pixel and channel, (a - b)^2 / 2 is an unbiased estimate of one
// render's variance, and its mean over the image estimates the mean per-pixel variance.
#pragma once
#include "common/paths.h"
#include "core/image/image.h"
#include "core/integrator/integrator.h"
#include "core/render/renderer.h"
#include "core/scene/builder.h"
#include "core/xml/xml.h"
#include <cmath>
#include <memory>
#include <string>
#include <tbb/global_control.h>
#include <vector>

namespace lptest {

inline double meanPixelVariance(const lp::Image& a, const lp::Image& b) {
  double sum = 0.0;
  const size_t n = size_t(a.width) * size_t(a.height) * 3;
  for (size_t p = 0; p < size_t(a.width) * size_t(a.height); ++p)
    for (size_t c = 0; c < 3; ++c) {
      const double d = double(a.pixels[p * size_t(a.channels) + c]) - double(b.pixels[p * size_t(b.channels) + c]);
      sum += 0.5 * d * d;
    }
  return sum / double(n);
}

// An integrator built from its XML element, e.g. <integrator type="bdpt">...</integrator>.
inline std::shared_ptr<lp::Integrator> makeIntegrator(const std::string& element) {
  const lp::XmlNodePtr root = lp::parseSceneString("<scene version=\"0.6.0\">" + element + "</scene>", "integrator.xml");
  return std::dynamic_pointer_cast<lp::Integrator>(lp::buildObject(root->children.at(0).node));
}

inline lp::RenderResult renderWithSeed(lp::Scene& scene, uint32_t spp, uint64_t seed) {
  scene.sensor().sampler().setSeed(seed);
  scene.sensor().sampler().setSampleCount(int(spp));
  lp::RenderOptions options;
  options.progress = false;
  return lp::render(scene, options);
}

// The estimate of each of `pairs` seed pairs (firstSeed + 2k, firstSeed + 2k + 1).
inline std::vector<double> pairVariances(lp::Scene& scene, uint32_t spp, uint64_t firstSeed, int pairs,
                                         uint64_t* invalidSamples = nullptr) {
  std::vector<double> out;
  for (int k = 0; k < pairs; ++k) {
    const lp::RenderResult a = renderWithSeed(scene, spp, firstSeed + 2 * uint64_t(k));
    const lp::RenderResult b = renderWithSeed(scene, spp, firstSeed + 2 * uint64_t(k) + 1);
    if (invalidSamples) *invalidSamples += a.counters.invalidSamples + b.counters.invalidSamples;
    out.push_back(meanPixelVariance(a.image, b.image));
  }
  return out;
}

struct MeanAndSpread {
  double mean = 0.0, spread = 0.0;  // spread: the sample standard deviation of one value
};
inline MeanAndSpread meanAndSpread(const std::vector<double>& v) {
  MeanAndSpread r;
  for (double x : v) r.mean += x;
  r.mean /= double(v.size());
  double s2 = 0.0;
  for (double x : v) s2 += (x - r.mean) * (x - r.mean);
  r.spread = v.size() > 1 ? std::sqrt(s2 / double(v.size() - 1)) : 0.0;
  return r;
}

}  // namespace lptest
