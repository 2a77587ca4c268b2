// The microfacet distributions themselves: normalisation of D cos and of the visible-normal
// density (the Smith consistency condition), chi-square of both normal samplers, a few exact
// values, and the parameter rules of readMicrofacetSettings.
#include "core/bsdf/microfacet.h"
#include "rough_helpers.h"

using namespace lp;
using namespace lptest;
using namespace roughtest;

namespace {

MicrofacetType typeOf(const std::string& name) {
  return name == "beckmann" ? MicrofacetType::Beckmann : name == "ggx" ? MicrofacetType::GGX : MicrofacetType::Phong;
}

Chi2Options accurateOptions() {
  Chi2Options opts;
  opts.initialSplits = 16;  // narrow lobes (alpha = 0.05) need fine cells
  opts.integrationTolerance = 1e-6;
  return opts;
}

// Integral over the hemisphere of D(m) cos(theta_m) = 1 (Walter et al. 2007, eq. 4).
TEST(Microfacet, ProjectedAreaIsNormalised) {
  for (const std::string& name : distributions())
    for (const Roughness& r : roughnessGrid(true)) {
      const MicrofacetDistribution d(typeOf(name), r.alphaU, r.alphaV, false);
      const double integral = integrateOverSphere([&](const Vec3& m) { return double(d.pdfAll(m)); }, accurateOptions());
      EXPECT_NEAR(integral, 1.0, 1e-3) << d.toString();
    }
}

// Integral of D_wi(m) = G1(wi, m) max(0, wi.m) D(m) / cos(theta_i) = 1 (Heitz 2014, eq. 18): holds
// only with the exact Smith G1 of the distribution (Beckmann and GGX; Phong borrows Beckmann's).
TEST(Microfacet, VisibleNormalsAreNormalised) {
  for (const std::string name : {"beckmann", "ggx"})
    for (const Roughness& r : roughnessGrid(true))
      for (float c : {0.9f, 0.5f, 0.15f}) {
        const MicrofacetDistribution d(typeOf(name), r.alphaU, r.alphaV, true);
        const Vec3 wi = directionFromCos(c, 0.7f);
        const double integral =
            integrateOverSphere([&](const Vec3& m) { return double(d.pdfVisible(wi, m)); }, accurateOptions());
        EXPECT_NEAR(integral, 1.0, 1e-3) << d.toString() << " cos_i " << c;
      }
}

DirectionSampler normalSampler(const MicrofacetDistribution& d, const Vec3& wi, bool visible) {
  DirectionSampler s;
  s.sample = [d, wi, visible](const Point2& u, float, Vec3& m, bool& isDelta) {
    m = visible ? d.sampleVisibleNormal(wi, u) : d.sampleAll(u);
    isDelta = false;
    return m.z > 0.f;
  };
  s.pdf = [d, wi, visible](const Vec3& m) { return double(visible ? d.pdfVisible(wi, m) : d.pdfAll(m)); };
  return s;
}

TEST(Microfacet, NormalSamplersMatchTheirDensities) {
  uint64_t seed = 11;
  for (const std::string& name : distributions())
    for (const Roughness& r : roughnessGrid(true)) {
      const MicrofacetDistribution d(typeOf(name), r.alphaU, r.alphaV, true);
      Chi2Options opts = accurateOptions();
      opts.sampleCount = 100000;
      opts.testCount = kChi2Tests;
      opts.seed = seed++;
      const Chi2Result all = chi2Test(normalSampler(d, Vec3(0, 0, 1), false), opts);
      EXPECT_TRUE(all.passed) << "D cos sampling " << d.toString() << "\n" << all.report;
      if (name == "phong") continue;  // no visible-normal sampler
      for (float c : {0.9f, 0.5f, 0.15f}) {
        opts.seed = seed++;
        const Vec3 wi = directionFromCos(c, 0.7f);
        const Chi2Result vis = chi2Test(normalSampler(d, wi, true), opts);
        EXPECT_TRUE(vis.passed) << "visible sampling " << d.toString() << " cos_i " << c << "\n" << vis.report;
      }
    }
}

TEST(Microfacet, ExactValues) {
  // D at the pole: Beckmann and GGX 1 / (pi alphaU alphaV); Phong (e + 2) / (2 pi), e = 2/alpha^2 - 2.
  const Vec3 z(0, 0, 1);
  EXPECT_NEAR(MicrofacetDistribution(MicrofacetType::Beckmann, 0.2f, 0.3f).D(z), 1.0 / (Pi * 0.06), 1e-4);
  EXPECT_NEAR(MicrofacetDistribution(MicrofacetType::GGX, 0.2f, 0.3f).D(z), 1.0 / (Pi * 0.06), 1e-4);
  EXPECT_NEAR(MicrofacetDistribution(MicrofacetType::Phong, 0.2f, 0.2f).D(z), (2.0 / 0.04 - 2.0 + 2.0) * Inv2Pi, 1e-3);
  // alphaU acts along +x: a facet tilted towards x is rarer than one tilted towards y when alphaU < alphaV.
  const MicrofacetDistribution aniso(MicrofacetType::Beckmann, 0.1f, 0.4f);
  const Vec3 tiltX = glm::normalize(Vec3(0.2f, 0, 1)), tiltY = glm::normalize(Vec3(0, 0.2f, 1));
  EXPECT_NEAR(aniso.D(tiltX) / aniso.D(tiltY), std::exp(-0.04 / 0.01 + 0.04 / 0.16), 1e-4);
  // Smith G1: 1 at normal incidence; GGX closed form 2 / (1 + sqrt(1 + alpha^2 tan^2)).
  const MicrofacetDistribution ggx(MicrofacetType::GGX, 0.5f, 0.5f);
  EXPECT_FLOAT_EQ(ggx.G1(z, z), 1.f);
  const Vec3 v = directionFromCos(0.5f);
  EXPECT_NEAR(ggx.G1(v, z), 2.0 / (1.0 + std::sqrt(1.0 + 0.25 * 3.0)), 1e-6);
  // Beckmann: Walter et al. 2007, eq. 27's rational fit is within 0.35% of the exact form used here.
  const MicrofacetDistribution beck(MicrofacetType::Beckmann, 0.5f, 0.5f);
  const double a = 1.0 / (0.5 * std::sqrt(3.0));
  EXPECT_NEAR(beck.G1(v, z), (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a), 0.0035);
  // The back of a facet is never visible.
  EXPECT_EQ(beck.G1(Vec3(0.9f, 0, 0.1f), glm::normalize(Vec3(-1, 0, 0.1f))), 0.f);
}

TEST(Microfacet, SettingsFollowMitsubaRules) {
  Properties p;
  MicrofacetSettings s = readMicrofacetSettings(p, true);
  EXPECT_EQ(s.type, MicrofacetType::Beckmann);
  EXPECT_TRUE(s.isotropic());
  EXPECT_FLOAT_EQ(s.alphaU->maximum(), 0.1f);
  EXPECT_TRUE(s.sampleVisible);

  Properties phong;
  phong.setString("distribution", "AS");
  EXPECT_EQ(readMicrofacetSettings(phong, true).type, MicrofacetType::Phong);
  EXPECT_FALSE(readMicrofacetSettings(phong, true).sampleVisible);

  Properties unknown;
  unknown.setString("distribution", "cauchy");
  EXPECT_THROW(readMicrofacetSettings(unknown, true), LoadError);
  // Mitsuba 0.6: alphaU and alphaV each default to alpha (itself 0.1), so alpha may stand beside
  // them and either may be given alone.
  Properties both;
  both.setFloat("alpha", 0.1f);
  both.setFloat("alphaU", 0.2f);
  both.setFloat("alphaV", 0.2f);
  const MicrofacetSettings bothS = readMicrofacetSettings(both, true);
  EXPECT_TRUE(bothS.isotropic());
  EXPECT_FLOAT_EQ(bothS.alphaU->maximum(), 0.2f);
  Properties onlyU;
  onlyU.setFloat("alphaU", 0.2f);
  const MicrofacetSettings onlyUS = readMicrofacetSettings(onlyU, true);
  EXPECT_FALSE(onlyUS.isotropic());
  EXPECT_FLOAT_EQ(onlyUS.alphaU->maximum(), 0.2f);
  EXPECT_FLOAT_EQ(onlyUS.alphaV->maximum(), 0.1f);
  Properties alphaAndV;
  alphaAndV.setFloat("alpha", 0.3f);
  alphaAndV.setFloat("alphaV", 0.05f);
  const MicrofacetSettings alphaAndVS = readMicrofacetSettings(alphaAndV, true);
  EXPECT_FLOAT_EQ(alphaAndVS.alphaU->maximum(), 0.3f);
  EXPECT_FLOAT_EQ(alphaAndVS.alphaV->maximum(), 0.05f);
  EXPECT_EQ(alphaAndVS.at(makeTestInteraction()).alphaV(), 0.05f);
  EXPECT_THROW(readMicrofacetSettings(onlyU, false), LoadError);
  Properties aniso;
  aniso.setFloat("alphaU", 0.2f);
  aniso.setFloat("alphaV", 0.3f);
  EXPECT_FALSE(readMicrofacetSettings(aniso, true).isotropic());
  EXPECT_THROW(readMicrofacetSettings(aniso, false), LoadError);
  Properties negative;
  negative.setFloat("alpha", -0.1f);
  EXPECT_THROW(readMicrofacetSettings(negative, true), LoadError);
}

TEST(Microfacet, PluginsRejectBadParameters) {
  Properties sameIOR;
  sameIOR.setFloat("intIOR", 1.3f);
  sameIOR.setFloat("extIOR", 1.3f);
  EXPECT_THROW(makeBSDF("roughdielectric", sameIOR), LoadError);
  EXPECT_THROW(makeBSDF("roughplastic", sameIOR), LoadError);
  Properties aniso;
  aniso.setFloat("alphaU", 0.2f);
  aniso.setFloat("alphaV", 0.3f);
  EXPECT_THROW(makeBSDF("roughplastic", aniso), LoadError);
  EXPECT_NO_THROW(makeBSDF("roughconductor", aniso));
  // A lone alphaU is anisotropic against alphaV = alpha = 0.1 (Mitsuba 0.6 defaults).
  Properties loneU, explicitUV;
  loneU.setFloat("alphaU", 0.3f);
  explicitUV.setFloat("alphaU", 0.3f);
  explicitUV.setFloat("alphaV", 0.1f);
  for (const char* plugin : {"roughconductor", "roughdielectric"}) {
    auto a = makeBSDF(plugin, loneU), b = makeBSDF(plugin, explicitUV);
    const SurfaceInteraction si = makeTestInteraction();
    const Vec3 wi = glm::normalize(Vec3(0.3f, 0.2f, 0.9f)), wo = glm::normalize(Vec3(-0.5f, 0.1f, 0.8f));
    const float fa = a->eval(si, wi, wo, TransportMode::Radiance).x;
    EXPECT_GT(fa, 0.f) << plugin;
    EXPECT_EQ(fa, b->eval(si, wi, wo, TransportMode::Radiance).x) << plugin;
  }
  Properties metal;
  metal.setString("material", "unobtainium");
  EXPECT_THROW(makeBSDF("roughconductor", metal), LoadError);
}

}  // namespace
