// The same seed and spp give the same pixels whatever the thread count; different seeds give
// different (independent) noise.
#include "common/render.h"
#include <gtest/gtest.h>

namespace {

lp::Image render(const std::string& scene, int threads, uint64_t seed, const std::string& sampler = "") {
  lptest::RenderRequest r;
  r.scene = scene;
  r.integrator = "path";
  r.spp = 4;
  r.seed = seed;
  r.threads = threads;
  r.defines = {{"width", "64"}, {"height", "64"}};
  return lptest::renderImage(r);
}

TEST(Determinism, ThreadCountDoesNotChangePixels) {
  const std::string scene = lptest::sourceDir() + "/scenes/cornell-box/scene.xml";
  const lp::Image one = render(scene, 1, 11), two = render(scene, 2, 11), four = render(scene, 4, 11);
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  EXPECT_EQ(one.pixels, two.pixels);
  EXPECT_EQ(one.pixels, four.pixels);
}

TEST(Determinism, SeedsChangeTheNoise) {
  const std::string scene = lptest::sourceDir() + "/scenes/cornell-box/scene.xml";
  const lp::Image a = render(scene, 2, 1), b = render(scene, 2, 2);
  const lp::ImageMetrics m = lp::compareImages(a, b);
  EXPECT_GT(m.rmse, 0.01);
  EXPECT_EQ(m.nonFiniteValues, 0u);
}

}  // namespace
