// The render loop: a time limit stops after whole passes, and the image equals a render of
// exactly that many passes with the same seed (pixel samples are keyed by pixel, pass and seed).
#include "common/render.h"
#include "core/render/renderer.h"
#include "test_scenes.h"
#include <gtest/gtest.h>
#include <tbb/global_control.h>

namespace {

// Renders the lit room with a sampler of `spp` samples; reports the sampler's sampleCount after
// the render in *sampleCountAfter.
lp::RenderResult renderLitRoom(const lp::RenderOptions& ro, uint64_t seed, uint32_t spp = 4,
                               int* sampleCountAfter = nullptr) {
  auto scene = lptest::buildFromXml(lptest::litRoomXml(), {{"width", "24"}, {"height", "16"}, {"spp", std::to_string(spp)}});
  scene->sensor().sampler().setSeed(seed);
  lp::RenderResult r = lptest::renderExpectingValidSamples(*scene, ro, "the lit room");
  if (sampleCountAfter) *sampleCountAfter = scene->sensor().sampler().sampleCount();
  return r;
}

TEST(Renderer, TimeLimitStopsAfterWholePassesThatMatchAFixedSampleCount) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  lp::RenderOptions timed;
  timed.timeLimit = 0.3;
  timed.progress = false;
  int sampleCountAfter = 0;
  const lp::RenderResult a = renderLitRoom(timed, 17, 4, &sampleCountAfter);
  std::printf("  %u passes in %.3f s\n", a.passes, a.seconds);
  ASSERT_GE(a.passes, 1u);
  EXPECT_FALSE(a.interrupted);
  // The time limit decided the pass count, so the sampler now says it (not the scene's 4).
  EXPECT_EQ(sampleCountAfter, int(a.passes));
  // One camera sample per pixel per pass, none lost: the passes were whole.
  EXPECT_EQ(a.counters.samples + a.counters.invalidSamples, uint64_t(24 * 16) * a.passes);

  lp::RenderOptions fixed;
  fixed.progress = false;
  const lp::RenderResult b = renderLitRoom(fixed, 17, a.passes);
  EXPECT_EQ(b.passes, a.passes);
  ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i) differing += a.image.pixels[i] != b.image.pixels[i];
  EXPECT_EQ(differing, 0u);

  // A different seed gives a different image (so the equality above is not vacuous).
  const lp::RenderResult c = renderLitRoom(fixed, 18, a.passes);
  differing = 0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i) differing += a.image.pixels[i] != c.image.pixels[i];
  EXPECT_GT(differing, 0u);
}

TEST(Renderer, TimeLimitWithASampleCountStopsAtTheSampleCount) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  lp::RenderOptions ro;
  ro.timeLimit = 100.0;
  ro.stopAtSampleCount = true;
  ro.progress = false;
  int sampleCountAfter = 0;
  EXPECT_EQ(renderLitRoom(ro, 1, 3, &sampleCountAfter).passes, 3u);
  EXPECT_EQ(sampleCountAfter, 3);
}

}  // namespace
