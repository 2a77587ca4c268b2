// Invalid radiance (NaN, Inf, negative) never reaches the film: the SampleSink drops and counts
// it, and a render whose emitter radiance overflows to Inf (two finite factors whose product is
// not) reports it and writes finite pixels.
#include "common/render.h"
#include "core/integrator/integrator.h"
#include "core/plugin/plugin.h"
#include "core/render/renderer.h"
#include "test_scenes.h"
#include <cmath>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <limits>
#include <tbb/global_control.h>

namespace {

std::shared_ptr<lp::ReconstructionFilter> boxFilter() {
  lp::Properties p("box");
  return std::dynamic_pointer_cast<lp::ReconstructionFilter>(
      lp::PluginRegistry::instance().create(lp::ObjectKind::RFilter, "box", p));
}

TEST(SampleSink, DropsAndCountsNaNInfinityAndNegativeValues) {
  auto filter = boxFilter();
  lp::ImageBlock block({0, 0}, {4, 4}, filter.get());
  lp::SplatList splats;
  lp::Counters counters;
  lp::SampleSink sink(block, splats, counters, 1.f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const lp::Point2 px(1.5f, 1.5f);
  sink.add(px, lp::Spectrum(nan, 1.f, 1.f));
  EXPECT_EQ(counters.invalidSamples, 1u);
  sink.add(px, lp::Spectrum(1.f, inf, 1.f));
  EXPECT_EQ(counters.invalidSamples, 2u);
  sink.add(px, lp::Spectrum(1.f, 1.f, -0.5f));
  EXPECT_EQ(counters.invalidSamples, 3u);
  sink.add(px, lp::Spectrum(-inf));
  EXPECT_EQ(counters.invalidSamples, 4u);
  EXPECT_EQ(counters.samples, 0u);
  for (const glm::dvec4& v : block.data()) EXPECT_EQ(v, glm::dvec4(0.0));
  // Splats: the same rule.
  sink.splat(px, lp::Spectrum(nan));
  sink.splat(px, lp::Spectrum(inf, 0.f, 0.f));
  sink.splat(px, lp::Spectrum(0.f, -1.f, 0.f));
  EXPECT_EQ(counters.invalidSamples, 7u);
  EXPECT_TRUE(splats.empty());
  EXPECT_EQ(counters.splats, 0u);
  // Valid values pass through and are counted as samples / splats.
  sink.add(px, lp::Spectrum(2.f, 0.f, 3.f));
  sink.splat(px, lp::Spectrum(1.f));
  EXPECT_EQ(counters.samples, 1u);
  EXPECT_EQ(counters.splats, 1u);
  EXPECT_EQ(counters.invalidSamples, 7u);
  const glm::dvec4 pixel = block.data()[1 * 4 + 1];
  EXPECT_EQ(pixel, glm::dvec4(2.0, 0.0, 3.0, 1.0));
}

TEST(SampleSink, SplatsCarryTheFilmsLightImageScaleAndPixelSamplesDoNot) {
  // A 2x2 crop of a 4x4 film: light paths start once per rendered pixel, so each splat counts
  // for 16 / 4 = 4 full-film light paths.
  lp::Properties p("hdrfilm");
  p.setInt("width", 4);
  p.setInt("height", 4);
  p.setInt("cropOffsetX", 1);
  p.setInt("cropOffsetY", 1);
  p.setInt("cropWidth", 2);
  p.setInt("cropHeight", 2);
  auto film = std::dynamic_pointer_cast<lp::Film>(lp::PluginRegistry::instance().create(lp::ObjectKind::Film, "hdrfilm", p));
  ASSERT_TRUE(film);
  EXPECT_EQ(film->lightImageScale(), 4.f);
  auto filter = boxFilter();
  lp::ImageBlock block({1, 1}, {2, 2}, filter.get());
  lp::SplatList splats;
  lp::Counters counters;
  lp::SampleSink sink(block, splats, counters, film->lightImageScale());
  sink.splat(lp::Point2(0.5f, 3.5f), lp::Spectrum(1.f, 2.f, 0.f));
  sink.add(lp::Point2(1.5f, 1.5f), lp::Spectrum(1.f, 2.f, 0.f));
  ASSERT_EQ(splats.size(), 1u);
  EXPECT_EQ(splats[0].value, lp::Spectrum(4.f, 8.f, 0.f));
  EXPECT_EQ(block.data()[size_t(block.border()) * (2 + 2 * block.border()) + block.border()],
            glm::dvec4(1.0, 2.0, 0.0, 1.0));
}

TEST(SampleSink, OverflowingEmitterRadianceIsReportedAndThePixelsStayFinite) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  // 1e30 x 1e30 is beyond float's range (3.4e38): the radiance becomes +Inf when it is evaluated.
  auto scene = lptest::buildFromXml(lptest::litRoomXml(),
                                    {{"radiance", "1e30"}, {"radianceScale", "1e30"}, {"width", "16"}, {"height", "16"}});
  scene->sensor().sampler().setSampleCount(2);
  lp::RenderOptions ro;
  ro.progress = false;
  // lp::render itself, not lptest::renderExpectingValidSamples: this render must have invalid samples.
  const lp::RenderResult r = lp::render(*scene, ro);
  std::printf("  invalid samples %llu of %llu\n", (unsigned long long)r.counters.invalidSamples,
              (unsigned long long)(r.counters.invalidSamples + r.counters.samples));
  EXPECT_GT(r.counters.invalidSamples, 0u);
  EXPECT_EQ(r.counters.invalidSamples + r.counters.samples, 16u * 16u * 2u);
  for (float v : r.image.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.f) << v;
}

// The render helper of every other render test (tests/common/render.h) fails the test on the
// same render: invalid samples cannot pass unnoticed.
TEST(SampleSink, TheTestsRenderHelperFailsARenderWithInvalidSamples) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  auto scene = lptest::buildFromXml(lptest::litRoomXml(),
                                    {{"radiance", "1e30"}, {"radianceScale", "1e30"}, {"width", "8"}, {"height", "8"}});
  scene->sensor().sampler().setSampleCount(1);
  lp::RenderOptions ro;
  ro.progress = false;
  EXPECT_NONFATAL_FAILURE(lptest::renderExpectingValidSamples(*scene, ro, "the overflowing room"),
                          "the overflowing room: ");
  // And a valid render passes it.
  auto valid = lptest::buildFromXml(lptest::litRoomXml(), {{"width", "8"}, {"height", "8"}});
  valid->sensor().sampler().setSampleCount(1);
  EXPECT_EQ(lptest::renderExpectingValidSamples(*valid, ro, "the lit room").counters.invalidSamples, 0u);
}

}  // namespace
