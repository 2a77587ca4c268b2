// The path tracer's hideEmitters: a light seen directly renders black, but its light still
// reaches the walls. Hiding changes no random numbers, so with the same seed every pixel that
// cannot see the light must be exactly the same as without hiding.
#include "common/render.h"
#include "core/render/renderer.h"
#include "test_scenes.h"
#include <gtest/gtest.h>
#include <tbb/global_control.h>

namespace {

constexpr int W = 32, H = 32, Grid = 8;

// Per pixel: how many of Grid x Grid camera rays through it hit the emitter first.
std::vector<int> lightCoverage(const lp::Scene& scene) {
  std::vector<int> hits(W * H, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int j = 0; j < Grid; ++j)
        for (int i = 0; i < Grid; ++i) {
          lp::Ray ray;
          scene.sensor().sampleRay(lp::Point2(x + (i + 0.5f) / Grid, y + (j + 0.5f) / Grid), lp::Point2(0.5f), ray);
          lp::SurfaceInteraction si;
          if (scene.intersect(ray, si) && si.shape->emitter()) ++hits[y * W + x];
        }
  return hits;
}

lp::RenderResult renderRoom(bool hide) {
  auto scene = lptest::buildFromXml(lptest::litRoomXml(), {{"hide", hide ? "true" : "false"}, {"spp", "8"}});
  scene->sensor().sampler().setSeed(5);
  lp::RenderOptions ro;
  ro.progress = false;
  return lptest::renderExpectingValidSamples(*scene, ro, hide ? "the lit room, emitters hidden" : "the lit room");
}

TEST(HideEmitters, DirectlySeenLightIsBlackButStillLightsTheRoom) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  auto scene = lptest::buildFromXml(lptest::litRoomXml());
  const std::vector<int> coverage = lightCoverage(*scene);
  const lp::Image shown = renderRoom(false).image, hidden = renderRoom(true).image;
  ASSERT_EQ(shown.width, W);

  // A pixel "near" the light has a light-covered pixel within one pixel (so the test does not
  // depend on sub-grid slivers of the light's edge).
  auto nearLight = [&](int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx >= 0 && yy >= 0 && xx < W && yy < H && coverage[yy * W + xx] > 0) return true;
      }
    return false;
  };
  int fullyLit = 0, farPixels = 0, litFar = 0;
  double shownLight = 0, hiddenLight = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float a = shown.at(x, y, 1), b = hidden.at(x, y, 1);
      if (coverage[y * W + x] == Grid * Grid) {
        ++fullyLit;
        shownLight += a;
        hiddenLight += b;
        EXPECT_EQ(b, 0.f) << "hidden light pixel " << x << "," << y;
      } else if (!nearLight(x, y)) {
        ++farPixels;
        litFar += b > 0.f;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(shown.at(x, y, c), hidden.at(x, y, c)) << x << "," << y << " channel " << c;
      }
    }
  std::printf("  %d pixels see only the light (mean %.3f shown, %.3f hidden); %d pixels away from it, %d lit\n", fullyLit,
              shownLight / std::max(1, fullyLit), hiddenLight / std::max(1, fullyLit), farPixels, litFar);
  ASSERT_GT(fullyLit, 4);
  EXPECT_NEAR(shownLight / fullyLit, 10.0, 1e-4);  // radiance 10, seen from its emitting side
  EXPECT_GT(farPixels, W * H / 2);
  EXPECT_GT(litFar, farPixels / 2);  // the walls are lit with the emitter hidden
}

}  // namespace
