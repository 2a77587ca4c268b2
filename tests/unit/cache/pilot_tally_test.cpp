// pcbpt's pilot tally (src/plugins/integrators/pcbpt/pilot.h): which film positions belong to
// which pilot pixel, sums that do not depend on the order threads add in (so that autoSelect's
// choice is the same for every thread count), and the per-pass variance it reports.
#include "pilot.h"
#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>
#include <random>

using lp::pcbpt::PilotTally;

TEST(PilotTally, EveryPilotPixelAndOnlyThoseHaveAnIndex) {
  const lp::Vec2i offset(3, 5), size(37, 22);
  const PilotTally tally(offset, size, 4, 2);
  ASSERT_EQ(tally.pixelCount(), size_t(((37 - 2 + 3) / 4) * ((22 - 2 + 3) / 4)));
  std::vector<int> hits(tally.pixelCount(), 0);
  for (int y = offset.y - 2; y < offset.y + size.y + 2; ++y)
    for (int x = offset.x - 2; x < offset.x + size.x + 2; ++x)
      for (const float d : {0.0f, 0.5f, 0.999f}) {
        const long i = tally.indexOf(lp::Point2(float(x) + d, float(y) + d));
        if (i < 0) continue;
        ASSERT_LT(size_t(i), tally.pixelCount());
        EXPECT_EQ(tally.pixel(size_t(i)), lp::Vec2i(x, y));
        ++hits[size_t(i)];
      }
  for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i], 3) << "pilot pixel " << i;
}

TEST(PilotTally, ACropNarrowerThanAStepStillHasAPixel) {
  const PilotTally tally(lp::Vec2i(10, 10), lp::Vec2i(1, 2), 8, 1);
  ASSERT_EQ(tally.pixelCount(), size_t(1));
  EXPECT_EQ(tally.pixel(0), lp::Vec2i(10, 11));
  EXPECT_EQ(tally.indexOf(lp::Point2(10.5f, 11.5f)), 0);
  EXPECT_EQ(tally.indexOf(lp::Point2(10.5f, 10.5f)), -1);
}

// The same values added in two orders give the same moments to the last bit, and the variance
// is the sample variance over the passes averaged over the pixels.
TEST(PilotTally, SumsDoNotDependOnTheOrderAndTheVarianceIsTheSampleVariance) {
  const lp::Vec2i size(8, 8);
  PilotTally a(lp::Vec2i(0), size, 2, 1), b(lp::Vec2i(0), size, 2, 1);
  std::mt19937_64 rng(5);
  std::lognormal_distribution<double> value(-2.0, 2.0);
  const int passes = 5, perPixel = 30;
  std::vector<std::vector<double>> passValue(a.pixelCount(), std::vector<double>(passes, 0.0));
  for (int p = 0; p < passes; ++p) {
    std::vector<std::pair<size_t, double>> adds;
    for (size_t i = 0; i < a.pixelCount(); ++i)
      for (int k = 0; k < perPixel; ++k) adds.push_back({i, value(rng)});
    for (const auto& [i, v] : adds) a.add(i, 0, v);
    std::shuffle(adds.begin(), adds.end(), rng);
    for (const auto& [i, v] : adds) {
      b.add(i, 0, v);
      passValue[i][size_t(p)] += v;
    }
    a.endPass();
    b.endPass();
  }
  EXPECT_EQ(a.variance(0), b.variance(0));
  EXPECT_EQ(a.mean(0), b.mean(0));
  double expected = 0.0, mean = 0.0;
  for (const auto& values : passValue) {
    const double m = std::accumulate(values.begin(), values.end(), 0.0) / passes;
    double ss = 0.0;
    for (double v : values) ss += (v - m) * (v - m);
    expected += ss / (passes - 1);
    mean += m;
  }
  expected /= double(passValue.size());
  mean /= double(passValue.size());
  // The fixed point rounds each value down to a multiple of 2^-24: a pixel's pass sum of
  // perPixel values is low by less than perPixel * 2^-24.
  const double resolution = perPixel * 0x1p-24;
  EXPECT_NEAR(a.mean(0), mean, resolution);
  EXPECT_NEAR(a.variance(0), expected, 1e-6 * expected);
  EXPECT_EQ(a.clamped(), 0u);
}

// The pilot traces the emitter subpaths of its own pixels only, so a splat stands for
// pixelsPerPilotPixel of a pass's light paths and its variance is divided by that.
TEST(PilotTally, TheSplatsVarianceIsThatOfAWholePassOfLightPaths) {
  PilotTally t(lp::Vec2i(0), lp::Vec2i(4, 4), 2, 1);  // 4 pilot pixels, each for 4 pixels
  ASSERT_EQ(t.pixelsPerPilotPixel(), 4.0);
  t.add(0, 0, 1.0);
  t.add(0, 0, 8.0, true);
  t.endPass();
  t.add(0, 0, 3.0);
  t.add(0, 0, 4.0, true);
  t.endPass();
  // Pixel 0: own samples 1, 3 (variance 2), splats 8, 4 (variance 8, over 4: 2); others 0.
  EXPECT_NEAR(t.variance(0), (2.0 + 2.0) / 4.0, 1e-6);
  EXPECT_NEAR(t.mean(0), (1.0 + 8.0 + 3.0 + 4.0) / 2.0 / 4.0, 1e-6);
}

TEST(PilotTally, OnePassHasNoVarianceAndHugeValuesAreClampedAndCounted) {
  PilotTally t(lp::Vec2i(0), lp::Vec2i(4, 4), 2, 2);
  t.add(0, 1, 1e12);
  t.add(0, 1, -3.0);  // never negative: dropped
  t.endPass();
  EXPECT_EQ(t.variance(1), 0.0);
  EXPECT_EQ(t.clamped(), 1u);
  EXPECT_GT(t.mean(1), 0.0);
}
