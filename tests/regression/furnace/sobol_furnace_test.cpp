// The sobol sampler in a render: the furnace (scenes/furnace with sampler=sobol) converges to
// its exact value Le / (1 - albedo), or to its first maxDepth terms, within four standard errors
// of the image mean, and the image does not depend on the thread count. Each pixel's points are
// scrambled with its own hash, so the pixels are independent estimates and their spread gives the
// standard error, as for the independent sampler in furnace_test.cpp.
//
// It found a real bug: sobol's startStream() cut the index to 32 bits, dropping the pass that
// the importance cache keeps in the high bits, so pcbpt drew the same cache paths in every pass
// and its furnace came out at 2.00384 +- 0.00080 for the exact 2 (4.8 standard errors; maxDepth
// 3: 1.75173 +- 0.00077 for 1.75); fixed: 1.99996 +- 0.00079 and 1.75005 +- 0.00077.
// Broken variant rejected as well: next1D() not advancing the dimension (1D numbers repeat until
// a next2D() call): bdpt gave 2.00414 +- 0.00084 and pcbpt 2.00393 +- 0.00086 (path, whose
// repeated pair is only Russian roulette and the choice among the one emitter, passed).
#include "common/integrators.h"
#include "common/pixel_stats.h"
#include "common/render.h"
#include <cmath>
#include <gtest/gtest.h>

namespace {

lptest::RenderRequest sobolFurnace(const lptest::IntegratorUnderTest& integrator, int maxDepth, int threads,
                                   uint32_t spp = 256) {
  lptest::RenderRequest r;
  r.scene = lptest::sourceDir() + "/scenes/furnace/scene.xml";
  r.integrator = integrator.name;
  r.params = integrator.params;
  r.defines = {{"sampler", "sobol"}, {"albedo", "0.5"}, {"Le", "1"}, {"maxDepth", std::to_string(maxDepth)}};
  r.spp = spp;
  r.seed = 7;
  r.threads = threads;
  return r;
}

class SobolFurnace : public ::testing::TestWithParam<lptest::IntegratorUnderTest> {};

TEST_P(SobolFurnace, ConvergesToTheNeumannSeries) {
  const std::string integrator = GetParam().testName();
  for (int maxDepth : {-1, 3}) {
    const lp::RenderResult result = lptest::renderScene(sobolFurnace(GetParam(), maxDepth, 2));
    const double expected = maxDepth < 0 ? 2.0 : (1.0 - std::pow(0.5, maxDepth)) / 0.5;
    const lptest::MeanAndError s = lptest::pixelMeanAndError(result.image, 0);
    std::cout << integrator << " sobol, maxDepth " << maxDepth << ": mean " << s.mean << " +- " << s.standardError
              << " (expected " << expected << ")\n";
    EXPECT_GT(s.standardError, 0.0);
    EXPECT_NEAR(s.mean, expected, 4.0 * s.standardError + 1e-6 * expected) << integrator << " maxDepth " << maxDepth;
    EXPECT_LT(s.standardError, 0.002 * expected) << "the tolerance must stay under 0.8%, so a 2% bias cannot pass";
  }
}

// 96 x 96 pixels are nine 32-pixel tiles, so two threads share the work (the furnace's 32 x 32
// is a single tile, which one thread renders whatever the count).
TEST_P(SobolFurnace, ThreadCountDoesNotChangePixels) {
  lptest::RenderRequest r = sobolFurnace(GetParam(), -1, 1, 4);
  r.defines["width"] = r.defines["height"] = "96";
  const lp::Image one = lptest::renderImage(r);
  r.threads = 2;
  const lp::Image two = lptest::renderImage(r);
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  EXPECT_EQ(one.pixels, two.pixels);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SobolFurnace, ::testing::ValuesIn(lptest::integratorsUnderTest()),
                         [](const ::testing::TestParamInfo<lptest::IntegratorUnderTest>& info) { return info.param.testName(); });

}  // namespace
