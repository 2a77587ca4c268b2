// The bias test: hand-computed arithmetic, and both sides on synthetic noisy renders.
#include "core/error.h"
#include "metrics/compare.h"
#include "test_images.h"
#include <gtest/gtest.h>

using imagetest::noisyRender;
using imagetest::scaled;
using imagetest::truthImage;

namespace {

lp::Image constant(int width, int height, float value) {
  lp::Image image(width, height, 3);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

// value + amplitude * (+1/-1 checkerboard): cancels exactly in every 2x2 block.
lp::Image checkered(int width, int height, float value, float amplitude) {
  lp::Image image = constant(width, height, value);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) += ((x + y) % 2 ? amplitude : -amplitude);
  return image;
}

lp::BiasTestResult run(const lp::Image& a1, const lp::Image& a2, const lp::Image& ref, const lp::Image& refA,
                       const lp::Image& refB, const lp::BiasTestOptions& options = {}) {
  return lp::runBiasTest({{a1, "A1.exr"}, {a2, "A2.exr"}, {ref, "R.exr"}, {refA, "RA.exr"}, {refB, "RB.exr"}}, options);
}

// Two independent renders of the truth, and a reference made of two less noisy halves.
struct SyntheticCase {
  lp::Image truth, ours1, ours2, refA, refB, ref;
  SyntheticCase(uint64_t seed, double oursNoise = 0.05, double refNoise = 0.03)
      : truth(truthImage(160, 90)),  // 40 x 23 blocks, the last row partial (90 = 22*4 + 2)
        ours1(noisyRender(truth, oursNoise, 4 * seed)),
        ours2(noisyRender(truth, oursNoise, 4 * seed + 1)),
        refA(noisyRender(truth, refNoise, 4 * seed + 2)),
        refB(noisyRender(truth, refNoise, 4 * seed + 3)),
        ref(lp::scaledAverage(refA, refB, 1.0)) {}
};

}  // namespace

TEST(BiasTest, HandComputedNumbers) {
  // Block size 2 removes the checkerboard, leaving constant blocks of 1.1, 0.9 / 1.05, 0.95:
  // MSE(A1,A2) = 0.04, MSE(RA,RB) = 0.01, so expected = 0.04/4 + 0.01/4 = 0.0125, and
  // MSE((A1+A2)/2, R) = (1.0 - 0.9)^2 = 0.01: ratio 0.8. The means differ by 1/0.9.
  const lp::Image a1 = checkered(6, 4, 1.1f, 0.3f), a2 = checkered(6, 4, 0.9f, -0.2f);
  const lp::Image refA = checkered(6, 4, 1.05f, 0.1f), refB = constant(6, 4, 0.95f), ref = constant(6, 4, 0.9f);
  lp::BiasTestOptions options;
  options.blockSize = 2;
  const lp::BiasTestResult r = run(a1, a2, ref, refA, refB, options);
  EXPECT_EQ(r.blocksX, 3);
  EXPECT_EQ(r.blocksY, 2);
  EXPECT_NEAR(r.mseOursHalves, 0.04, 1e-7);
  EXPECT_NEAR(r.mseReferenceHalves, 0.01, 1e-7);
  EXPECT_NEAR(r.sigmaOurs2, 0.02, 1e-7);
  EXPECT_NEAR(r.sigmaReference2, 0.0025, 1e-7);
  EXPECT_NEAR(r.expectedMse, 0.0125, 1e-7);
  EXPECT_NEAR(r.mseAverageVsReference, 0.01, 1e-7);
  EXPECT_NEAR(r.ratio, 0.8, 1e-5);
  EXPECT_TRUE(r.ratioPass);
  for (double ratio : r.meanRatio) EXPECT_NEAR(ratio, 1.0 / 0.9, 1e-6);
  EXPECT_FALSE(r.meanPass);
  EXPECT_FALSE(r.pass);
  EXPECT_NE(r.report.find("ratio = 0.8"), std::string::npos) << r.report;
  EXPECT_NE(r.report.find("FAIL"), std::string::npos) << r.report;

  // Per pixel (B = 1) the checkerboards count as noise: different numbers.
  options.blockSize = 1;
  EXPECT_GT(run(a1, a2, ref, refA, refB, options).mseOursHalves, 0.1);
}

TEST(BiasTest, IndependentUnbiasedRendersPassForSeveralSeeds) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const SyntheticCase s(seed);
    const lp::BiasTestResult r = run(s.ours1, s.ours2, s.ref, s.refA, s.refB);
    EXPECT_TRUE(r.pass) << "seed " << seed << ": " << r.report;
    EXPECT_NEAR(r.ratio, 1.0, 0.15) << "seed " << seed;  // 2760 values: sampling spread ~0.04
    for (double ratio : r.meanRatio) EXPECT_NEAR(ratio, 1.0, 0.002) << "seed " << seed;
  }
}

TEST(BiasTest, RendersScaledBy102Fail) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const SyntheticCase s(seed);
    const lp::BiasTestResult r = run(scaled(s.ours1, 1.02f), scaled(s.ours2, 1.02f), s.ref, s.refA, s.refB);
    EXPECT_FALSE(r.pass) << "seed " << seed;
    EXPECT_FALSE(r.ratioPass) << "seed " << seed << ": " << r.report;
    EXPECT_GT(r.ratio, 2.0) << "seed " << seed;
    EXPECT_FALSE(r.meanPass) << "seed " << seed;
    // options.scale does the same multiplication.
    lp::BiasTestOptions options;
    options.scale = 1.02;
    const lp::BiasTestResult viaOption = run(s.ours1, s.ours2, s.ref, s.refA, s.refB, options);
    EXPECT_NEAR(viaOption.ratio, r.ratio, 1e-4 * r.ratio);
    EXPECT_FALSE(viaOption.pass);
  }
}

TEST(BiasTest, SpatialBiasWithTheRightMeanFailsOnTheRatio) {
  // +2% on the left half, -2% on the right: the channel means stay within 1%.
  const SyntheticCase s(11);
  lp::Image tilted1 = s.ours1, tilted2 = s.ours2;
  for (lp::Image* image : {&tilted1, &tilted2})
    for (int y = 0; y < image->height; ++y)
      for (int x = 0; x < image->width; ++x)
        for (int c = 0; c < 3; ++c) image->at(x, y, c) *= x < image->width / 2 ? 1.02f : 0.98f;
  const lp::BiasTestResult r = run(tilted1, tilted2, s.ref, s.refA, s.refB);
  EXPECT_TRUE(r.meanPass) << r.report;
  EXPECT_FALSE(r.ratioPass) << r.report;
  EXPECT_FALSE(r.pass);
}

TEST(BiasTest, NoisierReferenceRaisesTheExpectationNotTheRatio) {
  const SyntheticCase s(21, 0.05, 0.1);
  const lp::BiasTestResult r = run(s.ours1, s.ours2, s.ref, s.refA, s.refB);
  EXPECT_TRUE(r.pass) << r.report;
  EXPECT_GT(r.sigmaReference2, r.sigmaOurs2);  // 0.1^2/2 > 0.05^2 per pixel
}

TEST(BiasTest, BadInputsAreLoadErrorsOrFailures) {
  const SyntheticCase s(31);
  const lp::Image small = truthImage(80, 90);
  try {
    run(s.ours1, s.ours2, s.ref, small, s.refB);
    FAIL() << "no error";
  } catch (const lp::LoadError& e) {
    const std::string message = e.what();
    for (const char* part : {"A1.exr", "RA.exr", "160x90", "80x90"}) EXPECT_NE(message.find(part), std::string::npos) << message;
  }
  lp::BiasTestOptions options;
  options.blockSize = 0;
  EXPECT_THROW(run(s.ours1, s.ours2, s.ref, s.refA, s.refB, options), lp::LoadError);
  options = {};
  options.maxRatio = -1;
  EXPECT_THROW(run(s.ours1, s.ours2, s.ref, s.refA, s.refB, options), lp::LoadError);

  lp::Image withNaN = s.ours1;
  withNaN.at(3, 4, 1) = NAN;
  const lp::BiasTestResult r = run(withNaN, s.ours2, s.ref, s.refA, s.refB);
  EXPECT_EQ(r.nonFiniteValues, 1u);
  EXPECT_FALSE(r.pass);

  // Identical noise-free images: nothing to explain, and nothing needs explaining.
  const lp::BiasTestResult exact = run(s.truth, s.truth, s.truth, s.truth, s.truth);
  EXPECT_EQ(exact.ratio, 0.0);
  EXPECT_TRUE(exact.pass);
  const lp::BiasTestResult off = run(s.truth, s.truth, scaled(s.truth, 1.001f), s.truth, s.truth);
  EXPECT_TRUE(std::isinf(off.ratio));
  EXPECT_FALSE(off.pass);
}
