// bdpt against `path` on the project's own Cornell box (scenes/cornell-box), judged by the
// bias test of ../shared/references/README.md with two path renders standing in for the
// reference and its halves. Label slow: path needs many samples here (see below).
#include "common/paths.h"
#include "metrics/compare.h"
#include "render_helpers.h"
#include <gtest/gtest.h>

using namespace lp;

namespace {
std::shared_ptr<Scene> load(const std::string& path, const Defines& d, const std::string& params) {
  return bdpttest::loadScene(path, d, params);
}
}  // namespace

// bdpt against path on the project's own Cornell box, judged by the bias test with two path
// renders standing in for the reference and its halves.
TEST(BdptIntegrator, AgreesWithPathOnTheCornellBox) {
  const std::string file = lptest::sourceDir() + "/scenes/cornell-box/scene.xml";
  // path's noise on this box is heavy-tailed (two 8192-spp path renders differ by 0.5% in
  // mean, two 1024-spp bdpt renders by 0.003%), so path plays the noisy "reference" with many
  // samples, at a small resolution: with fewer path samples its variance estimate misses the
  // rare large contributions and the ratio is unreliable (64 or 512 spp gave ratios of 1.7).
  const Defines base = {{"width", "32"}, {"height", "32"}, {"maxDepth", "8"}};
  Defines dp = base, db = base;
  dp["integrator"] = "path";
  db["integrator"] = "bdpt";
  auto path = load(file, dp, "");
  auto bdpt = load(file, db, "");
  ASSERT_TRUE(path && bdpt);
  const Image p1 = bdpttest::render(*path, 8192, 1), p2 = bdpttest::render(*path, 8192, 2);
  const Image b1 = bdpttest::render(*bdpt, 1024, 1), b2 = bdpttest::render(*bdpt, 1024, 2);
  const Image pAvg = scaledAverage(p1, p2);
  BiasTestInputs in{{b1, "bdpt seed 1"}, {b2, "bdpt seed 2"}, {pAvg, "path (avg)"}, {p1, "path seed 1"}, {p2, "path seed 2"}};
  const BiasTestResult r = runBiasTest(in);
  EXPECT_TRUE(r.pass) << r.report;
  BiasTestOptions scaled;
  scaled.scale = 1.02;
  EXPECT_FALSE(runBiasTest(in, scaled).pass) << "the test must see a 2% bias";
}
