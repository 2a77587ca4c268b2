// The per-strategy sample counts of core/bidir/strategies.h: which strategies each configuration
// counts how often, and that the MIS weights of every strategy of a path still sum to one under
// each of them (bdpt's counts, pcbpt's correlated and uncorrelated misCounts, without the light
// image). A wrong count cannot bias an image (the weights always sum to one) but changes its
// noise, so the counts themselves are pinned here.
#include "core/bidir/mis.h"
#include "core/bidir/strategies.h"
#include "core/emitter/emitter.h"
#include <gtest/gtest.h>
#include <random>
#include <vector>

using lp::bidir::MisVertex;
using lp::bidir::StrategyCounts;

namespace {
// An emitter that is only its flags: all that the counts ask of the emitter x_0 lies on.
class FlagsOnly final : public lp::Emitter {
 public:
  explicit FlagsOnly(uint32_t flags) { flags_ = flags; }
  lp::Spectrum sampleDirect(const lp::Point3&, const lp::Point2&, lp::EmitterDirectSample&) const override {
    return lp::Spectrum(0.f);
  }
  float pdfDirect(const lp::Point3&, const lp::EmitterDirectSample&) const override { return 0.f; }
  lp::Spectrum sampleRay(const lp::Point2&, const lp::Point2&, lp::EmitterRaySample&) const override {
    return lp::Spectrum(0.f);
  }
  void pdfRay(const lp::Point3&, const lp::Normal3&, const lp::Vec3&, float& pos, float& dir) const override {
    pos = dir = 0.f;
  }
  lp::Spectrum power() const override { return lp::Spectrum(1.f); }
  std::string toString() const override { return "FlagsOnly"; }
};
}  // namespace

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

// pcbpt's cacheDirect adds a second technique of s = 1, t >= 2 (the cache's draws of emitter
// points), merged into s = 1's term (StrategyCounts). Over every strategy and both techniques
// the weights of a path sum to one, under both heuristics and several counts, for paths whose
// x_0 lies on an emitter the cache can join (a surface emitter, a sky); for one it cannot join
// (a point light, a directional light) the cached technique weighs nothing and the plain ones
// still sum to one. Leaving the cached technique out of a weight, or giving it weight where it
// cannot sample, fails here.
TEST(StrategyCounts, WeightsOfEveryTechniqueSumToOneWithTheCachesNextEventEstimation) {
  using lp::EmitterFlag::DeltaDirection;
  using lp::EmitterFlag::DeltaPosition;
  using lp::EmitterFlag::Infinite;
  using lp::EmitterFlag::Surface;
  const FlagsOnly area(Surface), sky(Infinite), point(DeltaPosition), sun(DeltaDirection | Infinite);
  const FlagsOnly* emitters[] = {&area, &sky, &point, &sun};
  struct Config {
    bool lightImage;
    double inner, direct;
  };
  const Config configs[] = {{true, 1.0, 1.0}, {true, 64.0, 1.0}, {true, 64.0, 16.0}, {false, 1.0, 16.0},
                            {true, 1.0, 0.25}, {true, 4.0, 1000.0}};
  const lp::bidir::MisHeuristic heuristics[] = {lp::bidir::MisHeuristic::Balance, lp::bidir::MisHeuristic::Power};
  std::mt19937_64 rng(17);
  int checked = 0, shared = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::vector<MisVertex> x = randomPath(rng);
    const int n = int(x.size());
    for (const FlagsOnly* e : emitters)
      for (const Config& cfg : configs)
        for (const auto h : heuristics) {
          StrategyCounts c;
          c.lightImage = cfg.lightImage;
          c.innerCount = cfg.inner;
          c.cachedDirect = cfg.direct;
          lp::bidir::MisPath mis{x.data(), n};
          mis.firstEmitter = e;
          double scratch[16];
          double sum = 0.0, cachedShare = 0.0;
          for (int s = 0; s <= n; ++s) {
            sum += c.weight(mis, s, false, h, scratch);
            const double cached = c.weight(mis, s, true, h, scratch);
            if (s != 1 || n < 3 || !lp::bidir::cacheCanJoinEmitter(e)) {
              if (s != 1 || n < 3) EXPECT_EQ(cached, c.weight(mis, s, false, h, scratch)) << "s=" << s;
              else EXPECT_EQ(cached, 0.0) << "n=" << n << ": the cache cannot join this emitter";
              continue;
            }
            cachedShare += cached;
          }
          if (!(sum + cachedShare > 0.0)) continue;
          EXPECT_NEAR(sum + cachedShare, 1.0, 1e-9) << "n=" << n << " inner=" << cfg.inner << " direct=" << cfg.direct;
          ++checked;
          if (cachedShare > 1e-6) ++shared;
        }
  }
  EXPECT_GT(checked, 50000);
  EXPECT_GT(shared, 10000);  // the cached technique does take weight
}

// The pilot weighs one sample under every candidate through misTerms: with the cached technique
// of s = 1, its weight must be StrategyCounts::weight's for each count pair and technique.
TEST(StrategyCounts, SplitTermsGiveTheWeightWithTheCachesNextEventEstimation) {
  const FlagsOnly area(lp::EmitterFlag::Surface);
  std::mt19937_64 rng(23);
  const double innerCounts[] = {1.0, 16.0, 64.0}, directCounts[] = {0.0, 1.0, 16.0, 0.5};
  const lp::bidir::MisHeuristic heuristics[] = {lp::bidir::MisHeuristic::Balance, lp::bidir::MisHeuristic::Power};
  int checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<MisVertex> x = randomPath(rng);
    const int n = int(x.size());
    lp::bidir::MisPath mis{x.data(), n};
    mis.firstEmitter = &area;
    for (const bool lightImage : {true, false})
      for (const auto h : heuristics) {
        double base[16], scratch[16];
        const double* ones = StrategyCounts{lightImage, 1.0}.fill(n, base);
        for (int s = 0; s <= n; ++s) {
          const lp::bidir::MisTerms terms = lp::bidir::misTerms(x.data(), n, s, ones, h);
          for (const double ci : innerCounts)
            for (const double cd : directCounts)
              for (const bool cached : {false, true}) {
                StrategyCounts c;
                c.lightImage = lightImage;
                c.innerCount = ci;
                c.cachedDirect = cd;
                double a = 1.0, b = 0.0;
                c.directCounts(n, &area, a, b);
                const double expected = c.weight(mis, s, cached, h, scratch);
                const double got = terms.weight(ci, a, b, cached && s == 1, h);
                EXPECT_NEAR(got, expected, 1e-12 + 1e-9 * expected) << "n=" << n << " s=" << s << " cd=" << cd;
                if (expected > 0.0) ++checked;
              }
        }
      }
  }
  EXPECT_GT(checked, 50000);
}
