// The MIS ratio sweep (core/bidir/mis.h) on hand-made paths: exact values for a two-vertex
// path, sums to one for random paths with delta vertices, heuristics and sample counts.
#include "core/bidir/mis.h"
#include <gtest/gtest.h>
#include <random>
#include <vector>

using lp::bidir::MisHeuristic;
using lp::bidir::MisVertex;
using lp::bidir::misWeight;
using lp::bidir::strategyFeasible;

namespace {

// Absolute path density of strategy s, straight from the definition (no ratios):
// p_s = prod_{i<s} pdfLight(x_i) * prod_{i>=s} pdfSensor(x_i).
double pathDensity(const std::vector<MisVertex>& x, int s) {
  double p = 1.0;
  for (int i = 0; i < int(x.size()); ++i) p *= i < s ? x[i].pdfLight : x[i].pdfSensor;
  return p;
}

}  // namespace

TEST(BidirMis, TwoVertexPathHasTheBalanceHeuristicOfTwoStrategies) {
  // An area-light point x_0 seen by a pinhole x_1: s = 0 (hit the light) against s = 1 (sample
  // it); s = 2 would need the light path to hit the pinhole.
  std::vector<MisVertex> x = {{0.25, 0.75, false}, {0.0, 1.0, false}};
  EXPECT_NEAR(misWeight(x.data(), 2, 0), 0.75, 1e-15);
  EXPECT_NEAR(misWeight(x.data(), 2, 1), 0.25, 1e-15);
  EXPECT_EQ(misWeight(x.data(), 2, 2), 0.0);
  // Power heuristic: p^2 / sum p^2.
  EXPECT_NEAR(misWeight(x.data(), 2, 0, nullptr, MisHeuristic::Power), 0.5625 / 0.625, 1e-15);
  // Counts: c_s p_s / sum c_i p_i.
  const double counts[3] = {3.0, 1.0, 1.0};
  EXPECT_NEAR(misWeight(x.data(), 2, 1, counts), 0.25 / (0.25 + 3.0 * 0.75), 1e-15);
}

TEST(BidirMis, WeightsMatchTheDefinitionAndSumToOneOnRandomPaths) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> logPdf(-12.0, 6.0), count(0.0, 4.0), unit(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 2 + int(rng() % 12);
    std::vector<MisVertex> x(static_cast<size_t>(n));
    for (auto& v : x) {
      v.pdfLight = std::exp(logPdf(rng));
      v.pdfSensor = std::exp(logPdf(rng));
      v.delta = unit(rng) < 0.15;
    }
    x[0].delta = false;
    x[n - 1].delta = false;
    if (unit(rng) < 0.3) x[0].pdfSensor = 0.0;     // a point light
    if (unit(rng) < 0.7) x[n - 1].pdfLight = 0.0;  // a pinhole
    std::vector<double> c(static_cast<size_t>(n) + 1);
    for (auto& v : c) v = count(rng);
    for (MisHeuristic h : {MisHeuristic::Balance, MisHeuristic::Power}) {
      for (const double* counts : {static_cast<const double*>(nullptr), static_cast<const double*>(c.data())}) {
        double sum = 0.0, reference = 0.0;
        std::vector<double> terms(size_t(n) + 1, 0.0);
        for (int s = 0; s <= n; ++s) {
          if (!strategyFeasible(x.data(), n, s)) continue;
          const double cp = (counts ? counts[s] : 1.0) * pathDensity(x, s);
          terms[size_t(s)] = h == MisHeuristic::Power ? cp * cp : cp;
          reference += terms[size_t(s)];
        }
        for (int s = 0; s <= n; ++s) {
          const double w = misWeight(x.data(), n, s, counts, h);
          sum += w;
          const double expected = reference > 0.0 ? terms[size_t(s)] / reference : 0.0;
          EXPECT_NEAR(w, expected, 1e-9 * std::max(1.0, expected)) << "trial " << trial << " s " << s;
        }
        if (reference > 0.0) {
          EXPECT_NEAR(sum, 1.0, 1e-9) << "trial " << trial;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(BidirMis, DeltaVerticesForbidConnectionsAtThemOnly) {
  // x_2 is a mirror: strategies s = 2 (connect x_1 - x_2) and s = 3 (x_2 - x_3) are impossible.
  std::vector<MisVertex> x = {{1, 1, false}, {1, 1, false}, {1, 1, true}, {1, 1, false}, {0, 1, false}};
  const int n = int(x.size());
  for (int s = 0; s <= n; ++s) {
    const bool expected = s == 0 || s == 1 || s == 4;
    EXPECT_EQ(strategyFeasible(x.data(), n, s), expected) << s;
  }
  EXPECT_NEAR(misWeight(x.data(), n, 1), 1.0 / 3.0, 1e-15);
  EXPECT_EQ(misWeight(x.data(), n, 2), 0.0);
}

TEST(BidirMis, AStrategyWithZeroSamplesGetsNoWeight) {
  std::vector<MisVertex> x = {{0.5, 2.0, false}, {1.5, 0.5, false}, {0.0, 1.0, false}};
  const double counts[4] = {1.0, 1.0, 0.0, 1.0};  // no t = 1 samples (lightImage = false)
  EXPECT_EQ(misWeight(x.data(), 3, 2, counts), 0.0);
  EXPECT_NEAR(misWeight(x.data(), 3, 0, counts) + misWeight(x.data(), 3, 1, counts), 1.0, 1e-15);
}
