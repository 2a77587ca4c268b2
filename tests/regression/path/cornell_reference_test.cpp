// The path tracer against Mitsuba 0.6's independent reference of the Cornell box bench scene,
// with the bias test of ../shared/references/README.md (4x4 blocks, ratio <= 1.3, means within
// 1%), at 64 spp per render (refs.tsv). The test must also fail for a render scaled by 1.02.
#include "common/render.h"
#include <gtest/gtest.h>

namespace {

lp::Image renderCornell(uint64_t seed) {
  lptest::RenderRequest r;
  r.scene = lptest::sharedDir() + "/scenes/cornell-box/bench.xml";
  r.integrator = "path";
  r.spp = 64;
  r.seed = seed;
  return lptest::renderImage(r);
}

TEST(PathReference, CornellBoxPassesForSeveralSeedPairsAndFailsWhenScaled) {
  LP_REQUIRE_SHARED();
  const lptest::Reference ref = lptest::loadReference("cornell-box-bdpt-2048spp");
  const std::pair<uint64_t, uint64_t> pairs[] = {{1, 2}, {3, 4}, {5, 6}};
  for (const auto& [s1, s2] : pairs) {
    const lp::Image a = renderCornell(s1), b = renderCornell(s2);
    const lp::BiasTestResult ok = lptest::biasTest(a, b, ref);
    std::cout << "seeds " << s1 << "," << s2 << ": " << ok.report << "\n";
    EXPECT_TRUE(ok.pass) << ok.report;
    EXPECT_LE(ok.ratio, 1.3);
    const lp::BiasTestResult scaled = lptest::biasTest(a, b, ref, 1.02);
    std::cout << "  scaled by 1.02: ratio " << scaled.ratio << "\n";
    EXPECT_FALSE(scaled.pass);
    EXPECT_GT(scaled.ratio, 5.0);
  }
}

}  // namespace
