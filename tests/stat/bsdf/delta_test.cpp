// Purely specular BSDFs: dielectric, thindielectric, conductor. Directions must be exact and the
// weights equal the analytic Fresnel terms; eval() and pdf() are 0 (delta lobes).
#include "bsdf_helpers.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"

using namespace lp;
using namespace lptest;

namespace {

const TransportMode kModes[] = {TransportMode::Radiance, TransportMode::Importance};

BSDFSample sampleOnce(const BSDF& b, const Vec3& wi, float uLobe, TransportMode m, bool* ok = nullptr) {
  BSDFSample s;
  const bool made = b.sample(makeTestInteraction(), wi, uLobe, Point2(0.3f, 0.7f), m, s);
  if (ok) *ok = made;
  return s;
}

void expectVecNear(const Vec3& a, const Vec3& b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Dielectric, ReflectionOnlyWeightIsFresnel) {
  Properties p;
  p.setFloat("specularTransmittance", 0.0);
  auto b = makeBSDF("dielectric", p);
  EXPECT_EQ(b->flags() & BSDFFlag::Transmission, 0u);
  const float eta = 1.5046f / 1.00028f;
  for (float c : {0.9f, 0.5f, 0.1f, -0.5f, -0.9f})
    for (TransportMode m : kModes) {
      const Vec3 wi = directionFromCos(c);
      const BSDFSample s = sampleOnce(*b, wi, 0.99f, m);
      expectVecNear(s.wo, reflect(wi));
      EXPECT_NEAR(s.weight.y, fresnelDielectric(c, eta), 1e-6f);
      EXPECT_EQ(s.sampledLobe, uint32_t(BSDFFlag::DeltaReflection));
      EXPECT_TRUE(isBlack(b->eval(makeTestInteraction(), wi, s.wo, m)));
      EXPECT_EQ(b->pdf(makeTestInteraction(), wi, s.wo, m), 0.f);
    }
}

TEST(Dielectric, TransmissionOnlyWeightHasTheEtaSquaredFactorInRadianceMode) {
  Properties p;
  p.setFloat("specularReflectance", 0.0);
  p.setFloat("intIOR", 1.5);
  p.setFloat("extIOR", 1.0);
  auto b = makeBSDF("dielectric", p);
  for (float c : {0.9f, 0.5f, 0.1f, -0.9f, -0.8f}) {  // from inside, cos 0.5 would be total reflection
    const Vec3 wi = directionFromCos(c);
    float cosT;
    const float F = fresnelDielectric(c, 1.5f, cosT);
    const float etaRel = c > 0.f ? 1.5f : 1.f / 1.5f;  // n(wo side) / n(wi side)
    for (TransportMode m : kModes) {
      const BSDFSample s = sampleOnce(*b, wi, 0.01f, m);
      EXPECT_EQ(s.sampledLobe, uint32_t(BSDFFlag::DeltaTransmission));
      expectVecNear(s.wo, refract(wi, cosT, 1.5f));
      // Snell's law on the sampled direction.
      EXPECT_NEAR(Frame::sinTheta(s.wo) * (c > 0.f ? 1.5f : 1.f), Frame::sinTheta(wi) * (c > 0.f ? 1.f : 1.5f), 1e-5f);
      const float expected = m == TransportMode::Radiance ? (1.f - F) / (etaRel * etaRel) : 1.f - F;
      EXPECT_NEAR(s.weight.x, expected, 1e-5f) << "cos " << c;
      EXPECT_NEAR(s.eta, etaRel, 1e-6f);
    }
  }
  // Total internal reflection with no reflectance: nothing leaves.
  bool ok = true;
  sampleOnce(*b, directionFromCos(-0.5f), 0.01f, TransportMode::Radiance, &ok);
  EXPECT_FALSE(ok);
}

TEST(Dielectric, LobeChoiceFollowsFresnelAndEnergyBalances) {
  Properties p;
  p.setFloat("intIOR", 1.5);
  p.setFloat("extIOR", 1.0);
  auto b = makeBSDF("dielectric", p);
  for (float c : {0.9f, 0.3f, -0.95f}) {
    const Vec3 wi = directionFromCos(c);
    const float F = fresnelDielectric(c, 1.5f);
    const float etaRel = c > 0.f ? 1.5f : 1.f / 1.5f;
    // Importance mode: weights are 1 and R + T = 1 exactly.
    const AlbedoEstimate imp = sampledAlbedo(*b, c, TransportMode::Importance, 100000);
    EXPECT_NEAR(imp.mean.y, 1.f, 1e-5f);
    // Radiance mode: the mean weight is F + (1 - F) / etaRel^2, so R + T etaRel^2 = 1.
    const AlbedoEstimate rad = sampledAlbedo(*b, c, TransportMode::Radiance, 100000);
    EXPECT_NEAR(rad.mean.y, F + (1.f - F) / (etaRel * etaRel), 4.f * rad.stdError.y + 1e-6f);
    // The share of reflected samples is F (binomial, 4 sigma).
    PCG32 rng(11, 3);
    int reflected = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) reflected += sampleOnce(*b, wi, rng.nextFloat(), TransportMode::Radiance).wo.z * c > 0.f;
    EXPECT_NEAR(double(reflected) / n, F, 4.0 * std::sqrt(F * (1.0 - F) / n) + 1e-6) << "cos " << c;
  }
}

TEST(Dielectric, IndexMatchedIsNull) {
  Properties p;
  p.setFloat("intIOR", 1.33);
  p.setFloat("extIOR", 1.33);
  auto b = makeBSDF("dielectric", p);
  EXPECT_EQ(b->flags() & BSDFFlag::Delta, uint32_t(BSDFFlag::Null));
  const Vec3 wi = directionFromCos(0.4f);
  const BSDFSample s = sampleOnce(*b, wi, 0.5f, TransportMode::Radiance);
  expectVecNear(s.wo, -wi);
  EXPECT_NEAR(s.weight.z, 1.f, 1e-6f);
}

TEST(Dielectric, NamedIORsAndErrors) {
  Properties p;
  p.setString("intIOR", "diamond");
  p.setString("extIOR", "water");
  auto b = makeBSDF("dielectric", p);
  Properties q;
  q.setFloat("specularTransmittance", 0.0);
  q.setString("intIOR", "diamond");
  q.setString("extIOR", "water");
  auto r = makeBSDF("dielectric", q);
  const BSDFSample s = sampleOnce(*r, directionFromCos(1.f), 0.5f, TransportMode::Radiance);
  const float eta = 2.419f / 1.333f;
  EXPECT_NEAR(s.weight.x, sqr((eta - 1.f) / (eta + 1.f)), 1e-5f);
  Properties bad;
  bad.setString("intIOR", "glass-ish");
  EXPECT_THROW(makeBSDF("dielectric", bad), LoadError);
}

TEST(ThinDielectric, SlabReflectanceAndStraightTransmission) {
  for (float c : {0.9f, 0.5f, 0.1f, -0.6f}) {
    const Vec3 wi = directionFromCos(c);
    const float R = fresnelDielectric(std::abs(c), 1.5f);
    const float T = 1.f - R;
    const float slabR = R + T * T * R / (1.f - R * R);
    Properties pr;
    pr.setFloat("intIOR", 1.5);
    pr.setFloat("extIOR", 1.0);
    pr.setFloat("specularTransmittance", 0.0);
    const BSDFSample r = sampleOnce(*makeBSDF("thindielectric", pr), wi, 0.5f, TransportMode::Radiance);
    expectVecNear(r.wo, reflect(wi));
    EXPECT_NEAR(r.weight.x, slabR, 1e-6f);
    Properties pt;
    pt.setFloat("intIOR", 1.5);
    pt.setFloat("extIOR", 1.0);
    pt.setFloat("specularReflectance", 0.0);
    for (TransportMode m : kModes) {
      const BSDFSample t = sampleOnce(*makeBSDF("thindielectric", pt), wi, 0.5f, m);
      expectVecNear(t.wo, -wi);
      EXPECT_NEAR(t.weight.x, 1.f - slabR, 1e-6f);  // no eta^2: the light exits into the same medium
    }
  }
}

TEST(Conductor, WeightIsConductorFresnel) {
  Spectrum eta, k;
  ASSERT_TRUE(lookupConductor("Au", eta, k));
  Properties p;
  p.setString("material", "Au");
  auto b = makeBSDF("conductor", p);
  const float air = 1.00028f;
  for (float c : {0.95f, 0.5f, 0.1f})
    for (TransportMode m : kModes) {
      const Vec3 wi = directionFromCos(c, 1.1f);
      const BSDFSample s = sampleOnce(*b, wi, 0.5f, m);
      expectVecNear(s.wo, reflect(wi));
      const Spectrum F = fresnelConductor(c, eta / air, k / air);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.weight[i], F[i], 1e-6f);
      EXPECT_TRUE(isBlack(b->eval(makeTestInteraction(), wi, s.wo, m)));
    }
  bool ok = true;
  sampleOnce(*b, directionFromCos(-0.5f), 0.5f, TransportMode::Radiance, &ok);
  EXPECT_FALSE(ok) << "the conductor is one-sided";
}

TEST(Conductor, ExplicitEtaKAndExteriorIndex) {
  Properties p;
  p.setColor("eta", Spectrum(1.5f));
  p.setColor("k", Spectrum(0.f, 1.f, 3.f));
  p.setFloat("extEta", 1.2);
  p.setColor("specularReflectance", Spectrum(0.5f));
  const BSDFSample s = sampleOnce(*makeBSDF("conductor", p), directionFromCos(0.6f), 0.5f, TransportMode::Radiance);
  const Spectrum F = fresnelConductor(0.6f, Spectrum(1.5f / 1.2f), Spectrum(0.f, 1.f, 3.f) / 1.2f);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.weight[i], 0.5f * F[i], 1e-6f);
  Properties mirror;
  mirror.setString("material", "none");
  const BSDFSample m = sampleOnce(*makeBSDF("conductor", mirror), directionFromCos(0.3f), 0.5f, TransportMode::Radiance);
  EXPECT_NEAR(m.weight.x, 1.f, 1e-6f);
  Properties bad;
  bad.setString("material", "Kryptonite");
  EXPECT_THROW(makeBSDF("conductor", bad), LoadError);
}

}  // namespace
