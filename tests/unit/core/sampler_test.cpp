// Samplers: streams keyed by (pixel, sample index, seed), reproducible and independent of
// the order in which pixels are visited; sobol's 2D points are stratified.
#include "core/plugin/plugin.h"
#include "core/sampler/sampler.h"
#include <gtest/gtest.h>
#include <set>

namespace {

std::shared_ptr<lp::Sampler> makeSampler(const std::string& type, uint64_t seed = 0) {
  lp::Properties p(type);
  p.setInt("sampleCount", 16);
  p.setInt("seed", int64_t(seed));
  return std::dynamic_pointer_cast<lp::Sampler>(lp::PluginRegistry::instance().create(lp::ObjectKind::Sampler, type, p));
}

std::vector<float> stream(lp::Sampler& s, lp::Vec2i pixel, uint32_t index, int n = 12) {
  s.startPixelSample(pixel, index);
  std::vector<float> v;
  for (int i = 0; i < n; ++i) {
    if (i % 3 == 2) {
      auto p = s.next2D();
      v.push_back(p.x);
      v.push_back(p.y);
    } else {
      v.push_back(s.next1D());
    }
  }
  return v;
}

class SamplerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SamplerTest, SameKeySameStreamWhateverCameBefore) {
  auto a = makeSampler(GetParam(), 3), b = makeSampler(GetParam(), 3);
  const auto first = stream(*a, {5, 7}, 2);
  stream(*b, {1, 1}, 0);  // b has been used for another pixel first
  stream(*b, {9, 2}, 5);
  EXPECT_EQ(first, stream(*b, {5, 7}, 2));
  auto c = b->clone();
  EXPECT_EQ(first, stream(*c, {5, 7}, 2));
}

TEST_P(SamplerTest, DifferentKeysDiffer) {
  auto s = makeSampler(GetParam(), 0), t = makeSampler(GetParam(), 1);
  const auto base = stream(*s, {5, 7}, 2);
  EXPECT_NE(base, stream(*s, {6, 7}, 2));
  EXPECT_NE(base, stream(*s, {5, 7}, 3));
  EXPECT_NE(base, stream(*t, {5, 7}, 2));
}

std::vector<float> streamValues(lp::Sampler& s, uint64_t stream, uint64_t index) {
  s.startStream(stream, index);
  std::vector<float> v;
  for (int i = 0; i < 8; ++i) v.push_back(s.next1D());
  return v;
}

// startStream(stream, index) streams (the importance cache's paths, index = pass << 32 | path)
// differ in every part of their key. Broken variant rejected, which sobol was: an index cut to
// its low 32 bits, so every pass of the cache drew the same paths.
TEST_P(SamplerTest, StreamsDifferInEveryPartOfTheirKey) {
  auto s = makeSampler(GetParam(), 0), t = makeSampler(GetParam(), 1);
  const uint64_t pass = 1ull << 32;
  const auto base = streamValues(*s, 77, 5);
  EXPECT_EQ(base, streamValues(*s, 77, 5));
  EXPECT_NE(base, streamValues(*s, 78, 5)) << "stream";
  EXPECT_NE(base, streamValues(*s, 77, 6)) << "index, low bits";
  EXPECT_NE(base, streamValues(*s, 77, 5 + pass)) << "index, high bits (the pass)";
  EXPECT_NE(base, streamValues(*s, 77, 5 + 3 * pass)) << "index, high bits (the pass)";
  EXPECT_NE(base, streamValues(*t, 77, 5)) << "seed";
}

TEST_P(SamplerTest, ValuesInUnitIntervalWithUniformMean) {
  auto s = makeSampler(GetParam());
  double sum = 0;
  int n = 0;
  for (int px = 0; px < 64; ++px)
    for (uint32_t i = 0; i < 16; ++i) {
      s->startPixelSample({px, 3}, i);
      for (int d = 0; d < 8; ++d) {
        const float v = s->next1D();
        ASSERT_GE(v, 0.f);
        ASSERT_LT(v, 1.f);
        sum += v;
        ++n;
      }
    }
  // Mean of n uniforms: standard deviation 1/sqrt(12 n); allow 4 of them.
  EXPECT_NEAR(sum / n, 0.5, 4.0 / std::sqrt(12.0 * n));
}

INSTANTIATE_TEST_SUITE_P(All, SamplerTest, ::testing::Values("independent", "sobol"));

TEST(Sobol, SixteenSamplesOfAPixelStratifyEvery2DDimension) {
  auto s = makeSampler("sobol", 9);
  for (int dim = 0; dim < 6; ++dim) {
    std::set<int> cells4x4, cells16x1;
    for (uint32_t i = 0; i < 16; ++i) {
      s->startPixelSample({3, 4}, i);
      for (int d = 0; d < dim; ++d) s->next2D();
      const lp::Point2 p = s->next2D();
      cells4x4.insert(int(p.x * 4) * 4 + int(p.y * 4));
      cells16x1.insert(int(p.x * 16));
    }
    // A (0,2)-net in base 2: one point in each of the 16 elementary intervals.
    EXPECT_EQ(cells4x4.size(), 16u) << "dimension pair " << dim;
    EXPECT_EQ(cells16x1.size(), 16u) << "dimension pair " << dim;
  }
}

}  // namespace
