// The furnace: inside a closed box that emits Le everywhere and reflects with albedo a, every
// pixel converges to Le / (1 - a). The tolerance is four standard errors of the image mean,
// estimated from the spread of the (independent) pixels.
#include "common/render.h"
#include <cmath>
#include <gtest/gtest.h>

namespace {

struct MeanAndError {
  double mean, standardError;
};

MeanAndError pixelStatistics(const lp::Image& img) {
  double sum = 0, sum2 = 0;
  const size_t n = size_t(img.width) * img.height;
  for (size_t i = 0; i < n; ++i) {
    const double v = img.pixels[i * 3];  // grey scene: all channels are equal
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / double(n);
  const double var = std::max(0.0, sum2 / double(n) - mean * mean);
  return {mean, std::sqrt(var / double(n))};
}

void expectFurnace(const std::string& integrator, double albedo, double Le) {
  lptest::RenderRequest r;
  r.scene = lptest::sourceDir() + "/scenes/furnace/scene.xml";
  r.integrator = integrator;
  r.defines = {{"albedo", std::to_string(albedo)}, {"Le", std::to_string(Le)}};
  r.spp = 64;
  r.seed = 7;
  const lp::Image img = lptest::renderImage(r);
  const MeanAndError s = pixelStatistics(img);
  const double expected = Le / (1.0 - albedo);
  if (albedo == 0.0) {
    // Nothing is reflected: every camera ray sees exactly Le.
    for (float v : img.pixels) ASSERT_EQ(v, float(Le));
    return;
  }
  EXPECT_GT(s.standardError, 0.0);
  EXPECT_NEAR(s.mean, expected, 4.0 * s.standardError + 1e-6 * expected)
      << integrator << " albedo " << albedo << ": mean " << s.mean << " +- " << s.standardError;
  for (size_t i = 0; i < img.pixels.size(); i += 3) {
    EXPECT_EQ(img.pixels[i], img.pixels[i + 1]);
    EXPECT_EQ(img.pixels[i], img.pixels[i + 2]);
  }
}

TEST(PathFurnace, HalfAlbedo) { expectFurnace("path", 0.5, 1.0); }
TEST(PathFurnace, HighAlbedo) { expectFurnace("path", 0.8, 0.5); }
TEST(PathFurnace, BlackWallsGiveEmissionOnly) { expectFurnace("path", 0.0, 2.0); }

TEST(PathFurnace, MaxDepthCountsSegments) {
  // With maxDepth = k the path tracer sums the first k terms of the Neumann series:
  // Le * (1 + a + ... + a^(k-1)).
  for (int k : {1, 2, 3}) {
    lptest::RenderRequest r;
    r.scene = lptest::sourceDir() + "/scenes/furnace/scene.xml";
    r.defines = {{"albedo", "0.5"}, {"maxDepth", std::to_string(k)}};
    r.spp = 32;
    const MeanAndError s = pixelStatistics(lptest::renderImage(r));
    const double expected = (1.0 - std::pow(0.5, k)) / 0.5;
    EXPECT_NEAR(s.mean, expected, 4.0 * s.standardError + 1e-6) << "maxDepth " << k;
  }
}

}  // namespace
