// The render loop: a time limit stops after whole passes, and the image equals a render of
// exactly that many passes with the same seed (pixel samples are keyed by pixel, pass and seed).
#include "core/render/renderer.h"
#include "test_scenes.h"
#include <gtest/gtest.h>
#include <tbb/global_control.h>

namespace {

lp::RenderResult renderLitRoom(const lp::RenderOptions& ro, uint64_t seed) {
  auto scene = lptest::buildFromXml(lptest::litRoomXml(), {{"width", "24"}, {"height", "16"}});
  scene->sensor().sampler().setSeed(seed);
  return lp::render(*scene, ro);
}

TEST(Renderer, TimeLimitStopsAfterWholePassesThatMatchAFixedSampleCount) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  lp::RenderOptions timed;
  timed.timeLimit = 0.3;
  timed.progress = false;
  const lp::RenderResult a = renderLitRoom(timed, 17);
  std::printf("  %u passes in %.3f s\n", a.passes, a.seconds);
  ASSERT_GE(a.passes, 1u);
  EXPECT_FALSE(a.interrupted);
  // One camera sample per pixel per pass, none lost: the passes were whole.
  EXPECT_EQ(a.counters.samples + a.counters.invalidSamples, uint64_t(24 * 16) * a.passes);

  lp::RenderOptions fixed;
  fixed.spp = a.passes;
  fixed.sppGiven = true;
  fixed.progress = false;
  const lp::RenderResult b = renderLitRoom(fixed, 17);
  EXPECT_EQ(b.passes, a.passes);
  ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i) differing += a.image.pixels[i] != b.image.pixels[i];
  EXPECT_EQ(differing, 0u);

  // A different seed gives a different image (so the equality above is not vacuous).
  const lp::RenderResult c = renderLitRoom(fixed, 18);
  differing = 0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i) differing += a.image.pixels[i] != c.image.pixels[i];
  EXPECT_GT(differing, 0u);
}

TEST(Renderer, TimeLimitWithASampleCountStopsAtTheSampleCount) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  lp::RenderOptions ro;
  ro.timeLimit = 100.0;
  ro.spp = 3;
  ro.sppGiven = true;
  ro.progress = false;
  EXPECT_EQ(renderLitRoom(ro, 1).passes, 3u);
}

}  // namespace
