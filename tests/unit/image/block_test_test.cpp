// The standardised block test (metrics/block_test.h): both sides on synthetic renders, the
// skewed noise it was built for, and its hand-checkable edge cases.
#include "core/error.h"
#include "metrics/block_test.h"
#include "metrics/compare.h"
#include "test_images.h"
#include <gtest/gtest.h>

using imagetest::noisyRender;
using imagetest::truthImage;

namespace {

struct Synthetic {
  lp::Image truth, refA, refB, ref;
  std::vector<lp::Image> renders;
  Synthetic(uint64_t seed, int n = 8, double noise = 0.1, double refNoise = 0.03)
      : truth(truthImage(160, 90)),
        refA(noisyRender(truth, refNoise, 1000 * seed)),
        refB(noisyRender(truth, refNoise, 1000 * seed + 1)),
        ref(lp::scaledAverage(refA, refB, 1.0)) {
    for (int i = 0; i < n; ++i) renders.push_back(noisyRender(truth, noise, 1000 * seed + 2 + uint64_t(i)));
  }
};

// Renders whose pixels are mostly a little low and rarely very high, with the truth's mean.
std::vector<lp::Image> skewedRenders(const lp::Image& truth, int n, uint64_t seed) {
  // Each pixel value is the truth times X, E[X] = 1: X = 0.5 with probability 0.9 and 5.5 with
  // probability 0.1, averaged over 16 "samples", so a 4x4 block mean is an average of 256.
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<lp::Image> out;
  for (int i = 0; i < n; ++i) {
    lp::Image image = truth;
    for (float& value : image.pixels) {
      double sum = 0;
      for (int k = 0; k < 16; ++k) sum += uniform(engine) < 0.1 ? 5.5 : 0.5;
      value = float(value * sum / 16.0);
    }
    out.push_back(image);
  }
  return out;
}

}  // namespace

TEST(BlockTest, UnbiasedRendersPassForEverySeedAndAScaleFails) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const Synthetic s(seed);
    const lp::BlockTestResult r = lp::runBlockTest(s.renders, s.ref, s.refA, s.refB);
    EXPECT_TRUE(r.pass) << r.report;
    EXPECT_NEAR(r.ratio, 1.0, 0.1) << r.report;
    EXPECT_EQ(r.judged, size_t(40 * 23 * 3));
    lp::BlockTestOptions scaled;
    scaled.scale = 1.02;
    const lp::BlockTestResult s2 = lp::runBlockTest(s.renders, s.ref, s.refA, s.refB, scaled);
    EXPECT_FALSE(s2.ratioPass) << s2.report;  // the block ratio alone sees 2% here
    EXPECT_FALSE(s2.meanPass);
  }
}

TEST(BlockTest, ALocalBiasFailsWhileTheMeansStayWithinTolerance) {
  Synthetic s(5);
  // 5% too bright in a 40 x 20 pixel corner: 5.6% of the image, the mean moves by 0.3%.
  for (lp::Image& image : s.renders)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 40; ++x)
        for (int c = 0; c < 3; ++c) image.at(x, y, c) *= 1.05f;
  const lp::BlockTestResult r = lp::runBlockTest(s.renders, s.ref, s.refA, s.refB);
  EXPECT_TRUE(r.meanPass) << r.report;
  EXPECT_FALSE(r.ratioPass) << r.report;
}

TEST(BlockTest, SkewedNoiseWithTheRightMeanPasses) {
  // The case that made the block's own sample variance unusable: most renders miss the rare
  // bright samples, so a low block mean comes with a low variance. With the variance pooled over
  // 3 x 3 blocks the ratio stays near 1. Shown to fail: with the block's own variance (no
  // pooling) these renders gave ratios of 1.36 to 1.40 (and the Gaussian ones above 1.18 to 1.27).
  const lp::Image truth = truthImage(160, 90);
  const lp::Image refA = noisyRender(truth, 0.002, 77), refB = noisyRender(truth, 0.002, 78);
  const lp::Image ref = lp::scaledAverage(refA, refB, 1.0);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const lp::BlockTestResult r = lp::runBlockTest(skewedRenders(truth, 8, seed), ref, refA, refB);
    EXPECT_TRUE(r.pass) << r.report;
    EXPECT_LT(r.ratio, 1.1) << r.report;
  }
}

TEST(BlockTest, AMeanAsNoisyAsARendersCommonFactorIsJudgedByItsStandardError) {
  // Each render carries one common factor of standard deviation 3% (as a PCBPT cache does for a
  // whole pass), so the mean of eight has a standard error of about 1.1%. The first group (of the
  // seeds tried in order) whose mean is more than 1% off and within three standard errors: the
  // fixed 1% alone fails it, and scaled by 1.1 it fails. Such a group's block ratio is about one
  // draw of F(1, 7) (the common factor's t^2), whatever the number of blocks: printed, it is why
  // the block test is less stable where one factor per render dominates (block_test.h).
  const lp::Image truth = truthImage(160, 90);
  const lp::Image refA = noisyRender(truth, 0.002, 7), refB = noisyRender(truth, 0.002, 8);
  const lp::Image ref = lp::scaledAverage(refA, refB, 1.0);
  bool found = false;
  for (uint64_t seed = 1; seed <= 50 && !found; ++seed) {
    std::mt19937_64 engine(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<lp::Image> renders;
    for (int i = 0; i < 8; ++i) {
      lp::Image image = noisyRender(truth, 0.01, 100 * seed + uint64_t(i));
      const double u1 = 1.0 - uniform(engine), u2 = uniform(engine);
      const float f = float(1.0 + 0.03 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2));
      for (float& v : image.pixels) v *= f;
      renders.push_back(image);
    }
    const lp::BlockTestResult r = lp::runBlockTest(renders, ref, refA, refB);
    if (std::abs(r.meanRatio[0] - 1.0) <= 0.01 || !r.meanPass) continue;
    found = true;
    std::cout << "seed " << seed << ": " << r.report << "\n";
    lp::BlockTestOptions strict;
    strict.meanSigmas = 0.0;
    EXPECT_FALSE(lp::runBlockTest(renders, ref, refA, refB, strict).meanPass);
    lp::BlockTestOptions biased;
    biased.scale = 1.1;
    EXPECT_FALSE(lp::runBlockTest(renders, ref, refA, refB, biased).meanPass);
  }
  EXPECT_TRUE(found);
}

TEST(BlockTest, NoiselessDifferenceCountsAsCappedAndBlackIsSkipped) {
  // Four identical renders (no variance) and an identical reference except one pixel.
  lp::Image image(8, 8, 3);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = 0.5f;  // rows 4..7 stay black
  const std::vector<lp::Image> renders(4, image);
  lp::Image ref = image;
  ref.at(1, 1, 0) = 0.6f;
  const lp::BlockTestResult r = lp::runBlockTest(renders, ref, ref, ref);
  // 2 x 2 blocks of 4 x 4, no variance anywhere: the black blocks and the grey block-channels
  // that match exactly are skipped; the one that differs counts as the cap.
  EXPECT_EQ(r.judged, 1u);
  EXPECT_EQ(r.capped, 1u);
  EXPECT_DOUBLE_EQ(r.statistic, 25.0);
  EXPECT_FALSE(r.pass);
}

TEST(BlockTest, BadInputsAreErrors) {
  const Synthetic s(9, 3);
  EXPECT_THROW(lp::runBlockTest(s.renders, s.ref, s.refA, s.refB), lp::LoadError);  // three renders
  const Synthetic t(9, 4);
  std::vector<lp::Image> renders = t.renders;
  renders[2] = lp::Image(10, 10, 3);
  EXPECT_THROW(lp::runBlockTest(renders, t.ref, t.refA, t.refB), lp::LoadError);
}
