// The per-strategy sample counts of core/bidir/strategies.h: which strategies each configuration
// counts how often, and that the MIS weights of every strategy of a path still sum to one under
// each of them (bdpt's counts, pcbpt's correlated and uncorrelated misCounts, without the light
// image). A wrong count cannot bias an image (the weights always sum to one) but changes its
// noise, so the counts themselves are pinned here.
#include "core/bidir/mis.h"
#include "core/bidir/strategies.h"
#include <gtest/gtest.h>
#include <random>
#include <vector>

using lp::bidir::MisVertex;
using lp::bidir::StrategyCounts;

namespace {
// A path of 2 to 11 vertices with densities over 15 decades, 10% delta vertices, and a pinhole
// sensor (its pdfLight zero).
std::vector<MisVertex> randomPath(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> logPdf(-10.0, 5.0), unit(0.0, 1.0);
  std::vector<MisVertex> x(size_t(2 + rng() % 10));
  for (auto& v : x) {
    v.pdfLight = std::exp(logPdf(rng));
    v.pdfSensor = std::exp(logPdf(rng));
    v.delta = unit(rng) < 0.1;
  }
  x.back().pdfLight = 0.0;
  return x;
}
}  // namespace

TEST(StrategyCounts, EachConfigurationCountsWhatItSamples) {
  double scratch[8];
  EXPECT_EQ(StrategyCounts{}.fill(6, scratch), nullptr);  // bdpt: every count one
  const double* noLight = StrategyCounts{false, 1.0}.fill(6, scratch);
  ASSERT_NE(noLight, nullptr);
  for (int s = 0; s <= 6; ++s) EXPECT_EQ(noLight[s], s == 5 ? 0.0 : 1.0) << "s=" << s;  // t = 1 is s = 5
  const double* pcbpt = StrategyCounts{true, 100.0}.fill(6, scratch);
  ASSERT_NE(pcbpt, nullptr);
  for (int s = 0; s <= 6; ++s) EXPECT_EQ(pcbpt[s], (s >= 2 && 6 - s >= 2) ? 100.0 : 1.0) << "s=" << s;
  const double* both = StrategyCounts{false, 100.0}.fill(3, scratch);  // n = 3: s = 2 is t = 1
  EXPECT_EQ(both[0], 1.0);
  EXPECT_EQ(both[1], 1.0);
  EXPECT_EQ(both[2], 0.0);
  EXPECT_EQ(both[3], 1.0);
}

TEST(StrategyCounts, WeightsOfEveryStrategySumToOneUnderEachConfiguration) {
  std::mt19937_64 rng(3);
  // bdpt, no light image, pcbpt's uncorrelated counts (M = 100), autoSelect's 4, 16 and 64, and
  // a count below one.
  const StrategyCounts configs[] = {{true, 1.0},  {false, 1.0}, {true, 100.0}, {false, 100.0}, {true, 4.0},
                                    {true, 16.0}, {true, 64.0}, {false, 64.0}, {true, 1.0 / 7.0}};
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::vector<MisVertex> x = randomPath(rng);
    const int n = int(x.size());
    for (const StrategyCounts& c : configs) {
      double scratch[16];
      const double* counts = c.fill(n, scratch);
      double sum = 0.0;
      int feasible = 0;
      for (int s = 0; s <= n; ++s) {
        const double w = lp::bidir::misWeight(x.data(), n, s, counts);
        EXPECT_GE(w, 0.0);
        sum += w;
        if (w > 0.0) ++feasible;
      }
      if (feasible == 0) continue;
      EXPECT_NEAR(sum, 1.0, 1e-9) << "n=" << n << " lightImage=" << c.lightImage << " inner=" << c.innerCount;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20000);
}

// pcbpt's automatic mode weighs one pilot sample under several inner counts at once through
// misTerms (mis.h). Its weight under every count must be misWeight's with that count filled in,
// for both heuristics, with and without the light image; a split that put a strategy in the
// wrong class (or left one out) fails here.
TEST(StrategyCounts, SplitTermsGiveTheWeightOfEveryInnerCount) {
  std::mt19937_64 rng(11);
  const double innerCounts[] = {1.0, 4.0, 16.0, 64.0, 0.25};
  const lp::bidir::MisHeuristic heuristics[] = {lp::bidir::MisHeuristic::Balance, lp::bidir::MisHeuristic::Power};
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<MisVertex> x = randomPath(rng);
    const int n = int(x.size());
    for (const bool lightImage : {true, false})
      for (const auto h : heuristics) {
        double base[16], scratch[16];
        const double* ones = StrategyCounts{lightImage, 1.0}.fill(n, base);
        for (int s = 0; s <= n; ++s) {
          const lp::bidir::MisTerms terms = lp::bidir::misTerms(x.data(), n, s, ones, h);
          for (const double c : innerCounts) {
            const double expected = lp::bidir::misWeight(x.data(), n, s, StrategyCounts{lightImage, c}.fill(n, scratch), h);
            const double got = terms.weight(c, h);
            EXPECT_NEAR(got, expected, 1e-12 + 1e-9 * expected) << "n=" << n << " s=" << s << " c=" << c;
            if (expected > 0.0) ++checked;
          }
        }
      }
  }
  EXPECT_GT(checked, 20000);
}
