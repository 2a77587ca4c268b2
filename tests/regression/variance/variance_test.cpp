// Variance regression: the mean per-pixel variance of path, bdpt and pcbpt at a fixed sample
// count, on the project's Cornell box and the veach-ajar bench, must not exceed the value
// recorded for the code as it is by more than the statistical error of the comparison. The bias
// tests cannot see noise: a wrong non-zero strategy count or a degraded MIS heuristic keeps the
// image unbiased, and since those tests divide by the render's own noise, a noisier change even
// passes them more easily.
//
// How the constants were recorded: per case, 48 seed pairs (1000, 1001), (1002, 1003), ...,
// disjoint from the seeds the test renders, each giving the mean over pixels and channels of
// (a - b)^2 / 2 (pixel_variance.h); `recorded` is the mean of the 48 values and `spread` their
// sample standard deviation. The test renders `pairs` pairs of its own and allows
//   mean of its pairs <= recorded + 4 * spread * sqrt(1/48 + 1/pairs),
// four standard errors of the difference of the two means.
//
// Broken variants the test rejected, the test's mean against its bound. Their weights still sum
// to one over the strategies that sample each path (for the uniform weights: wherever every
// feasible strategy can), so they add noise, not bias:
//  - bdpt counting each strategy with s >= 2 and t >= 2 as 10 samples (StrategyCounts
//    innerCount 10): AjarBdpt 6.79 > 3.26 (CornellBdpt 0.00165 passes its 0.00205);
//  - bdpt counting them as 0.1 samples: AjarBdpt 3.36 > 3.26 (Cornell passes);
//  - bdpt counting t = 1 as no samples while still splatting it (lightImage false in its
//    StrategyCounts): CornellBdpt 0.0503 > 0.00205, AjarBdpt 3.91 > 3.26;
//  - misWeight giving every feasible strategy the same weight: CornellBdpt 0.0226 > 0.00205,
//    CornellPcbpt 0.0261 > 0.00220, AjarBdpt 15.5 > 3.26, AjarPcbpt 16.3 > 1.91;
//  - path weighing next-event estimation and BSDF sampling 1/2 each: CornellPath 0.0881 >
//    0.0397, AjarPath 47.2 > 22.7.
// Not noisier, so not usable as broken variants (4 seed pairs from 1000): bdpt with
// sampleDirect = false (veach-ajar 2.81 against 2.76; Cornell box 32x32 equal to 1%) and pcbpt
// with misCounts = uncorrelated (veach-ajar 0.70 against 1.45, Cornell box 3% lower).
#include "common/paths.h"
#include "pixel_variance.h"
#include <gtest/gtest.h>
#include <cmath>
#include <iostream>
#include <sstream>

namespace {

struct VarianceCase {
  std::string name;
  bool shared;              // scene under ../shared/scenes (else the project's scenes/)
  std::string scene;        // path below that folder
  int width, height;
  std::string integrator;   // its XML element
  uint32_t spp;
  int pairs;                // seed pairs the test renders
  double recorded, spread;  // over RecordedPairs seed pairs (see above)
};

constexpr int RecordedPairs = 48;
constexpr double StandardErrors = 4.0;

const std::string AjarDepth = R"(<integer name="maxDepth" value="13"/>)";

const std::vector<VarianceCase>& cases() {
  static const std::vector<VarianceCase> c = {
      {"CornellPath", false, "cornell-box/scene.xml", 128, 128, R"(<integrator type="path"/>)", 2, 10, 0.03096, 0.00628},
      {"CornellBdpt", false, "cornell-box/scene.xml", 64, 64, R"(<integrator type="bdpt"/>)", 4, 4, 0.001479, 0.000274},
      {"CornellPcbpt", false, "cornell-box/scene.xml", 64, 64, R"(<integrator type="pcbpt"><boolean name="autoSelect" value="false"/></integrator>)", 4, 2, 0.001413, 0.000273},
      {"AjarPath", true, "veach-ajar/bench.xml", 64, 36, R"(<integrator type="path">)" + AjarDepth + "</integrator>", 4, 10, 14.97, 5.53},
      {"AjarBdpt", true, "veach-ajar/bench.xml", 64, 36, R"(<integrator type="bdpt">)" + AjarDepth + "</integrator>", 4, 6, 2.846, 0.240},
      {"AjarPcbpt", true, "veach-ajar/bench.xml", 64, 36, R"(<integrator type="pcbpt"><boolean name="autoSelect" value="false"/>)" + AjarDepth + "</integrator>", 4, 2, 1.452, 0.158},
  };
  return c;
}

// For GoogleTest's names of the cases (and ctest's): the case name, not the struct's bytes.
std::ostream& operator<<(std::ostream& os, const VarianceCase& c) { return os << c.name; }

class PixelVariance : public ::testing::TestWithParam<VarianceCase> {};

TEST_P(PixelVariance, DoesNotExceedTheRecordedValue) {
  const VarianceCase& c = GetParam();
  if (c.shared) LP_REQUIRE_SHARED();
  const std::string path = (c.shared ? lptest::sharedDir() + "/scenes/" : lptest::sourceDir() + "/scenes/") + c.scene;
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  const lp::XmlNodePtr root = lp::parseSceneFile(path, {{"width", std::to_string(c.width)}, {"height", std::to_string(c.height)}});
  const auto missing = lp::missingPlugins(*root);
  if (!missing.empty()) GTEST_SKIP() << missing.front().describe();
  auto scene = lp::buildScene(root);
  scene->setIntegrator(lptest::makeIntegrator(c.integrator));
  uint64_t invalid = 0;
  const std::vector<double> values = lptest::pairVariances(*scene, c.spp, 1, c.pairs, &invalid);
  const double measured = lptest::meanAndSpread(values).mean;
  const double bound = c.recorded + StandardErrors * c.spread * std::sqrt(1.0 / RecordedPairs + 1.0 / c.pairs);
  std::ostringstream report;
  report << c.name << ": mean pixel variance " << measured << " over " << c.pairs << " seed pairs; recorded "
         << c.recorded << " (spread " << c.spread << "), bound " << bound << " (" << bound / c.recorded << "x)";
  std::cout << report.str() << "\n";
  EXPECT_EQ(invalid, 0u) << c.name;
  EXPECT_LE(measured, bound) << report.str();
}

INSTANTIATE_TEST_SUITE_P(Renders, PixelVariance, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<VarianceCase>& i) { return i.param.name; });

}  // namespace
