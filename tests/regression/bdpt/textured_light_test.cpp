// bdpt against path on scenes/textured-sphere-light: a sphere light with a checkerboard
// radiance above a diffuse floor (64x64, 256 spp, maxDepth 2). path sees the light's texture
// through camera rays and BSDF-sampled hits, bdpt mostly through sampled points on the light
// (next-event estimation and light paths), so the two agree only if a sampled point reads the
// texture where a ray hitting it would. Judged by the bias test with two path renders standing
// in for the reference and its halves, as in path_agreement_test.cpp.
//
// Before the fix (sampled points on the sphere had uv (0, 0), a black cell, and light paths
// started with uv (0, 0) on every shape) the image means were path 0.833 and bdpt 0.0688 (12x
// darker), and this bias test failed with a ratio of 1.6e4; after it, path 1.0865 and bdpt
// 1.0862, ratio 0.80. (path was wrong too: its next-event estimation saw only the black cell,
// so the floor was lit only by BSDF-sampled hits.)
#include "common/render.h"
#include <gtest/gtest.h>

namespace {

lp::Image renderLight(const std::string& integrator, uint64_t seed) {
  lptest::RenderRequest r;
  r.scene = lptest::sourceDir() + "/scenes/textured-sphere-light/scene.xml";
  r.integrator = integrator;
  r.spp = 256;
  r.seed = seed;
  return lptest::renderImage(r);
}

TEST(TexturedSphereLight, BdptAgreesWithPath) {
  const lp::Image p1 = renderLight("path", 1), p2 = renderLight("path", 2);
  const lp::Image b1 = renderLight("bdpt", 1), b2 = renderLight("bdpt", 2);
  const lptest::Reference pathRef{lp::scaledAverage(p1, p2), p1, p2};
  const lp::BiasTestResult r = lptest::biasTest(b1, b2, pathRef);
  std::cout << "image means: path " << lp::channelMeans(pathRef.full)[0] << ", bdpt "
            << lp::channelMeans(lp::scaledAverage(b1, b2))[0] << "\n"
            << r.report << "\n";
  EXPECT_TRUE(r.pass) << r.report;
  // The test has teeth: a 2% scale must fail it.
  EXPECT_FALSE(lptest::biasTest(b1, b2, pathRef, 1.02).pass) << "the test must see a 2% bias";
}

}  // namespace
