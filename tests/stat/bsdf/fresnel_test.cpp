// Fresnel terms and named optical constants (core/bsdf/fresnel.h, core/bsdf/ior.h).
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include <gtest/gtest.h>

using namespace lp;

namespace {

TEST(Fresnel, DielectricNormalIncidenceAndSnell) {
  float cosT = 0.f;
  // ((n - 1) / (n + 1))^2 at normal incidence.
  EXPECT_NEAR(fresnelDielectric(1.f, 1.5f, cosT), 0.04f, 1e-6f);
  EXPECT_NEAR(cosT, -1.f, 1e-6f);
  // From inside at 60 degrees the critical angle (41.8 degrees) is exceeded: total reflection.
  EXPECT_EQ(fresnelDielectric(-0.5f, 1.5f, cosT), 1.f);
  EXPECT_EQ(cosT, 0.f);
  // Snell's law: sin(theta_t) = sin(theta_i) / 1.5, and the refracted direction obeys it.
  const float cosI = 0.6f;
  const float F = fresnelDielectric(cosI, 1.5f, cosT);
  EXPECT_NEAR(cosT, -std::sqrt(1.f - (1.f - cosI * cosI) / 2.25f), 1e-6f);
  const Vec3 wi(0.8f, 0.f, 0.6f);
  const Vec3 wt = refract(wi, cosT, 1.5f);
  EXPECT_NEAR(glm::length(wt), 1.f, 1e-6f);
  EXPECT_NEAR(wt.x, -0.8f / 1.5f, 1e-6f);
  // Reciprocity of the Fresnel term: the same value seen from the transmitted side.
  float back;
  EXPECT_NEAR(fresnelDielectric(cosT, 1.5f, back), F, 1e-6f);
  EXPECT_NEAR(back, cosI, 1e-6f);
  EXPECT_EQ(reflect(wi), Vec3(-0.8f, 0.f, 0.6f));
}

TEST(Fresnel, ConductorLimits) {
  // k = 0 reduces to the dielectric formula.
  for (float c : {1.f, 0.7f, 0.3f, 0.05f}) {
    EXPECT_NEAR(fresnelConductor(c, Spectrum(1.5f), Spectrum(0.f)).x, fresnelDielectric(c, 1.5f), 1e-5f);
  }
  // Normal incidence: ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
  const Spectrum f = fresnelConductor(1.f, Spectrum(0.2f), Spectrum(3.f));
  EXPECT_NEAR(f.x, (0.64f + 9.f) / (1.44f + 9.f), 1e-5f);
  // eta 0, k 1 is a perfect mirror; grazing incidence reflects everything.
  for (float c : {1.f, 0.5f, 0.01f}) EXPECT_NEAR(fresnelConductor(c, Spectrum(0.f), Spectrum(1.f)).y, 1.f, 1e-6f);
  EXPECT_NEAR(fresnelConductor(0.f, Spectrum(0.2f), Spectrum(3.f)).z, 1.f, 1e-6f);
}

TEST(Fresnel, DiffuseReflectance) {
  // Independent check: midpoint rule with many points on int_0^1 F(mu) 2 mu dmu.
  for (float eta : {1.33f, 1.5f, 1.f / 1.5f, 2.4f}) {
    double sum = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const float mu = (i + 0.5f) / n;
      sum += fresnelDielectric(mu, eta) * 2.0 * mu / n;
    }
    EXPECT_NEAR(fresnelDiffuseReflectance(eta), sum, 2e-5) << "eta " << eta;
  }
  // Energy balance of an interface: 1 - Fdr(1/eta) = (1 - Fdr(eta)) / eta^2 (light entering from
  // outside spreads over a cone of directions inside, then escapes with the internal Fdr).
  const float eta = 1.5f;
  EXPECT_NEAR(1.f - fresnelDiffuseReflectance(1.f / eta), (1.f - fresnelDiffuseReflectance(eta)) / (eta * eta), 1e-4f);
  EXPECT_EQ(fresnelDiffuseReflectance(1.f), 0.f);
}

TEST(IOR, NamesNumbersAndErrors) {
  Properties props;
  props.setString("intIOR", "water");
  props.setFloat("extIOR", 1.2);
  EXPECT_NEAR(lookupIOR(props, "intIOR", "bk7"), 1.333f, 1e-6f);
  EXPECT_NEAR(lookupIOR(props, "extIOR", "air"), 1.2f, 1e-6f);
  EXPECT_NEAR(lookupIOR(props, "missing", "bk7"), 1.5046f, 1e-6f);
  EXPECT_NEAR(lookupIOR(props, "missing", "polypropylene"), 1.49f, 1e-6f);
  props.setString("bad", "unobtainium");
  try {
    lookupIOR(props, "bad", "air");
    FAIL() << "no error for an unknown IOR name";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("diamond"), std::string::npos) << e.what();
  }
}

TEST(IOR, Conductors) {
  Spectrum eta, k;
  ASSERT_TRUE(lookupConductor("none", eta, k));
  EXPECT_NEAR(fresnelConductor(0.4f, eta, k).x, 1.f, 1e-6f);
  ASSERT_TRUE(lookupConductor("Cu", eta, k));
  // Copper reflects red far more than blue at normal incidence.
  const Spectrum f = fresnelConductor(1.f, eta, k);
  EXPECT_GT(f.x, 0.8f);
  EXPECT_LT(f.z, 0.65f);
  EXPECT_FALSE(lookupConductor("Unobtainium", eta, k));
}

}  // namespace
