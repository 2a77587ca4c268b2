// mask and bumpmap wrappers.
#include "bsdf_helpers.h"
#include "core/texture/texture.h"

using namespace lp;
using namespace lptest;

namespace {

const TransportMode kModes[] = {TransportMode::Radiance, TransportMode::Importance};

ObjectPtr diffuse(float r) {
  Properties p;
  p.setFloat("reflectance", r);
  return std::const_pointer_cast<BSDF>(makeBSDF("diffuse", p));
}

TEST(Mask, ChiSquareNullLobeAndScaledEval) {
  for (float opacity : {0.3f, 0.8f}) {
    Properties p;
    p.setFloat("opacity", opacity);
    p.addChild(diffuse(0.7f));
    auto b = makeBSDF("mask", p);
    EXPECT_NE(b->flags() & BSDFFlag::Null, 0u);
    for (float c : {0.9f, 0.5f, 0.1f, -0.5f})
      for (TransportMode m : kModes) {
        expectChi2(*b, c, m);
        expectWeightsConsistent(*b, c, m);
      }
    const SurfaceInteraction si = makeTestInteraction();
    const Vec3 wi = directionFromCos(0.6f), wo = directionFromCos(0.2f, 2.f);
    EXPECT_NEAR(b->eval(si, wi, wo, TransportMode::Radiance).x, opacity * 0.7f * InvPi, 1e-6f);
    // Pass-through: wo = -wi, weight 1, with probability 1 - opacity.
    BSDFSample s;
    ASSERT_TRUE(b->sample(si, wi, 0.999f, Point2(0.5f), TransportMode::Radiance, s));
    EXPECT_EQ(s.sampledLobe, uint32_t(BSDFFlag::Null));
    EXPECT_EQ(s.wo, -wi);
    EXPECT_NEAR(s.weight.x, 1.f, 1e-6f);
    // Mean weight: opacity * albedo + (1 - opacity).
    const AlbedoEstimate e = sampledAlbedo(*b, 0.6f, TransportMode::Radiance, 100000);
    EXPECT_NEAR(e.mean.x, opacity * 0.7f + (1.f - opacity), 4.f * e.stdError.x + 1e-6f);
  }
}

// Mitsuba 0.6: the opacity is a colour. The nested lobe is picked with probability lum(opacity)
// (Rec. 709), its value scaled by the colour; the pass-through weight is (1 - opacity) / (1 - lum).
TEST(Mask, ColourOpacityWeighsEachChannel) {
  const Spectrum opacity(0.9f, 0.2f, 0.5f);
  const float prob = luminance(opacity);  // 0.3705, far from the channel mean 0.533
  Properties p;
  p.setColor("opacity", opacity);
  p.addChild(diffuse(0.7f));
  auto b = makeBSDF("mask", p);
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 wi = directionFromCos(0.6f), wo = directionFromCos(0.2f, 2.f);
  const Spectrum f = b->eval(si, wi, wo, TransportMode::Radiance);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(f[c], opacity[c] * 0.7f * InvPi, 1e-6f) << c;
  EXPECT_NEAR(b->pdf(si, wi, wo, TransportMode::Radiance), prob * Frame::cosTheta(wo) * InvPi, 1e-6f);
  // Lobe choice at the luminance: just below it the nested BSDF, just above the pass-through.
  BSDFSample s;
  ASSERT_TRUE(b->sample(si, wi, prob * 0.999f, Point2(0.3f, 0.6f), TransportMode::Radiance, s));
  EXPECT_EQ(s.sampledLobe, uint32_t(BSDFFlag::DiffuseReflection));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.weight[c], 0.7f * opacity[c] / prob, 1e-5f) << c;
  ASSERT_TRUE(b->sample(si, wi, prob * 1.001f, Point2(0.3f, 0.6f), TransportMode::Radiance, s));
  EXPECT_EQ(s.sampledLobe, uint32_t(BSDFFlag::Null));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.weight[c], (1.f - opacity[c]) / (1.f - prob), 1e-5f) << c;
  for (TransportMode m : kModes) {
    expectChi2(*b, 0.5f, m);
    expectWeightsConsistent(*b, 0.5f, m);
  }
  // Unbiased per channel: the mean weight is opacity * albedo + (1 - opacity).
  const AlbedoEstimate e = sampledAlbedo(*b, 0.6f, TransportMode::Radiance, 200000);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(e.mean[c], opacity[c] * 0.7f + (1.f - opacity[c]), 4.f * e.stdError[c] + 1e-6f) << c;
}

// Fully transparent and fully opaque masks: only one lobe is ever sampled, with weight 1 x lobe.
TEST(Mask, OpacityZeroAndOne) {
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 wi = directionFromCos(0.6f), wo = directionFromCos(0.2f, 2.f);
  for (float opacity : {0.f, 1.f}) {
    Properties p;
    p.setFloat("opacity", opacity);
    p.addChild(diffuse(0.7f));
    auto b = makeBSDF("mask", p);
    EXPECT_NEAR(b->eval(si, wi, wo, TransportMode::Radiance).x, opacity * 0.7f * InvPi, 1e-6f);
    EXPECT_NEAR(b->pdf(si, wi, wo, TransportMode::Radiance), opacity * Frame::cosTheta(wo) * InvPi, 1e-6f);
    for (float uLobe : {0.f, 0.5f, OneMinusEpsilon}) {
      BSDFSample s;
      ASSERT_TRUE(b->sample(si, wi, uLobe, Point2(0.3f, 0.6f), TransportMode::Radiance, s));
      EXPECT_EQ(s.sampledLobe, opacity == 0.f ? uint32_t(BSDFFlag::Null) : uint32_t(BSDFFlag::DiffuseReflection));
      EXPECT_NEAR(s.weight.y, opacity == 0.f ? 1.f : 0.7f, 1e-6f);
      EXPECT_TRUE(std::isfinite(s.pdf) && s.pdf > 0.f);
    }
  }
}

// Height = slope * u: the bumped normal is (-slope, 0, 1) / |.| for dp/du = (1,0,0), dp/dv = (0,1,0).
class RampTexture final : public Texture {
 public:
  explicit RampTexture(float slope) : slope_(slope) {}
  Spectrum eval(const SurfaceInteraction& si) const override { return Spectrum(slope_ * si.uv.x); }
  Spectrum mean() const override { return Spectrum(0.5f * slope_); }
  float maximum() const override { return slope_; }
  std::string toString() const override { return "ramp"; }

 private:
  float slope_;
};

std::shared_ptr<const BSDF> bumped(float slope, ObjectPtr nested) {
  Properties p;
  p.addChild(std::make_shared<RampTexture>(slope));
  p.addChild(nested);
  return makeBSDF("bumpmap", p);
}

TEST(BumpMap, TiltsTheFrameByTheHeightGradient) {
  const float slope = 0.5f;
  auto b = bumped(slope, diffuse(0.6f));
  const SurfaceInteraction si = makeTestInteraction(Point2(0.3f, 0.4f));
  const Vec3 nBumped = glm::normalize(Vec3(-slope, 0.f, 1.f));
  // Above the original plane but below the tilted one: the nested diffuse sees it from behind.
  const Vec3 wi(0.f, 0.f, 1.f);
  const Vec3 hidden = glm::normalize(Vec3(0.95f, 0.f, 0.2f));
  ASSERT_LT(glm::dot(hidden, nBumped), 0.f);
  EXPECT_TRUE(isBlack(b->eval(si, wi, hidden, TransportMode::Radiance)));
  const Vec3 visible = glm::normalize(Vec3(-0.95f, 0.f, 0.2f));
  // The nested cosine is about the bumped normal; eval expresses it about the outer one.
  EXPECT_NEAR(b->eval(si, wi, visible, TransportMode::Radiance).x,
              0.6f * InvPi * glm::dot(visible, nBumped) / visible.z, 1e-5f);
  // The sampled distribution is the cosine lobe around the bumped normal.
  PCG32 rng(1, 2);
  Vec3 meanDir(0.f);
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    BSDFSample s;
    if (b->sample(si, wi, rng.nextFloat(), Point2(rng.nextFloat(), rng.nextFloat()), TransportMode::Radiance, s))
      meanDir += s.wo / float(n);
  }
  const Vec3 axis = glm::normalize(meanDir);
  EXPECT_NEAR(axis.x, nBumped.x, 0.01f);
  EXPECT_NEAR(axis.z, nBumped.z, 0.01f);
  // A flat height map changes nothing.
  auto flat = bumped(0.f, diffuse(0.6f));
  EXPECT_NEAR(flat->eval(si, wi, hidden, TransportMode::Radiance).x, 0.6f * InvPi, 1e-6f);
}

// Height = slope * u in one colour channel only: the gradient is the luminance's (Rec. 709, as
// Mitsuba 0.6), not the channel mean's.
class RedRampTexture final : public Texture {
 public:
  explicit RedRampTexture(float slope) : slope_(slope) {}
  Spectrum eval(const SurfaceInteraction& si) const override { return Spectrum(slope_ * si.uv.x, 0.f, 0.f); }
  Spectrum mean() const override { return Spectrum(0.5f * slope_, 0.f, 0.f); }
  float maximum() const override { return slope_; }
  std::string toString() const override { return "red ramp"; }

 private:
  float slope_;
};

TEST(BumpMap, ColourHeightActsThroughItsLuminance) {
  const float slope = 2.f;
  Properties p;
  p.addChild(std::make_shared<RedRampTexture>(slope));
  p.addChild(diffuse(0.6f));
  auto b = makeBSDF("bumpmap", p);
  const SurfaceInteraction si = makeTestInteraction(Point2(0.3f, 0.4f));
  const float lumSlope = luminance(Spectrum(slope, 0.f, 0.f));  // 0.425, the mean would give 0.667
  const Vec3 nBumped = glm::normalize(Vec3(-lumSlope, 0.f, 1.f));
  const Vec3 wi(0.f, 0.f, 1.f);
  for (float x : {-0.9f, -0.5f, 0.3f}) {
    const Vec3 wo = glm::normalize(Vec3(x, 0.1f, 0.4f));
    EXPECT_NEAR(b->eval(si, wi, wo, TransportMode::Radiance).x,
                0.6f * InvPi * std::max(0.f, glm::dot(wo, nBumped)) / wo.z, 1e-5f) << x;
  }
}

TEST(BumpMap, ChiSquareAndWeights) {
  Properties rd;
  rd.setFloat("alpha", 0.5);
  auto b = bumped(0.4f, std::const_pointer_cast<BSDF>(makeBSDF("roughdiffuse", rd)));
  for (float c : {0.9f, 0.5f})
    for (TransportMode m : kModes) {
      expectChi2(*b, c, m);
      expectWeightsConsistent(*b, c, m);
    }
}

}  // namespace
