// Mitsuba 0.6's ensureEnergyConservation (core/bsdf/energy.h): a bounded BSDF parameter above 1
// is scaled by 0.99 / maximum with one warning, unless ensureEnergyConservation is false.
#include "bsdf_helpers.h"
#include "core/bsdf/energy.h"
#include "core/log.h"
#include "core/texture/texture.h"
#include <functional>
#include <vector>

using namespace lp;
using namespace lptest;

namespace {

// Values that characterise a BSDF: eval and pdf at fixed direction pairs and the weights of
// samples drawn with fixed random numbers (so delta BSDFs are covered too).
std::vector<float> fingerprint(const BSDF& b) {
  const SurfaceInteraction si = makeTestInteraction();
  std::vector<float> out;
  for (float ci : {0.8f, 0.3f, -0.4f}) {
    const Vec3 wi = directionFromCos(ci);
    for (float co : {0.9f, 0.2f, -0.6f}) {
      const Vec3 wo = directionFromCos(co, 2.5f);
      const Spectrum f = b.eval(si, wi, wo, TransportMode::Radiance);
      out.insert(out.end(), {f.x, f.y, f.z, b.pdf(si, wi, wo, TransportMode::Radiance)});
    }
    for (float uLobe : {0.05f, 0.45f, 0.95f}) {
      BSDFSample s;
      const bool ok = b.sample(si, wi, uLobe, Point2(0.3f, 0.7f), TransportMode::Radiance, s);
      out.insert(out.end(), {ok ? 1.f : 0.f, s.weight.x, s.weight.y, s.weight.z, s.pdf});
    }
  }
  return out;
}

void expectSameBSDF(const BSDF& a, const BSDF& b, const std::string& what) {
  const std::vector<float> fa = fingerprint(a), fb = fingerprint(b);
  ASSERT_EQ(fa.size(), fb.size());
  int nonZero = 0;
  for (size_t i = 0; i < fa.size(); ++i) {
    EXPECT_NEAR(fa[i], fb[i], 1e-5f * std::max(1.f, std::abs(fb[i]))) << what << " value " << i;
    nonZero += fb[i] != 0.f;
  }
  EXPECT_GT(nonZero, 10) << what << ": the fingerprint must not be vacuous";
}

// Like makeBSDF, but on `props` itself, so its read marks can be checked afterwards.
std::shared_ptr<const BSDF> build(const std::string& name, Properties& props) {
  props.setPluginType(name);
  return std::dynamic_pointer_cast<const BSDF>(PluginRegistry::instance().create(ObjectKind::BSDF, name, props));
}

ObjectPtr nestedDiffuse() {
  Properties p;
  p.setFloat("reflectance", 0.6f);
  return std::const_pointer_cast<BSDF>(makeBSDF("diffuse", p));
}

struct Case {
  std::string plugin, key;
  Spectrum value;                          // above 1 in at least one channel
  std::function<void(Properties&)> extra;  // other parameters (nested BSDFs)
};

std::vector<Case> cases() {
  auto none = [](Properties&) {};
  auto withNested = [](Properties& p) { p.addChild(nestedDiffuse()); };
  auto rough = [](Properties& p) { p.setFloat("alpha", 0.3f); };
  return {
      {"diffuse", "reflectance", Spectrum(2.f, 0.5f, 1.f), none},
      {"diffuse", "diffuseReflectance", Spectrum(1.25f), none},
      {"roughdiffuse", "reflectance", Spectrum(0.4f, 1.6f, 0.8f), rough},
      {"plastic", "diffuseReflectance", Spectrum(1.5f, 0.5f, 0.5f), none},
      {"plastic", "specularReflectance", Spectrum(3.f), none},
      {"roughplastic", "diffuseReflectance", Spectrum(1.2f, 0.3f, 0.9f), rough},
      {"roughplastic", "specularReflectance", Spectrum(2.f), rough},
      {"conductor", "specularReflectance", Spectrum(1.1f, 2.f, 0.5f), none},
      {"roughconductor", "specularReflectance", Spectrum(4.f), rough},
      {"dielectric", "specularReflectance", Spectrum(2.f), none},
      {"dielectric", "specularTransmittance", Spectrum(1.5f, 1.f, 0.5f), none},
      {"thindielectric", "specularTransmittance", Spectrum(1.8f), none},
      {"roughdielectric", "specularReflectance", Spectrum(1.3f), rough},
      {"roughdielectric", "specularTransmittance", Spectrum(2.5f, 0.2f, 1.f), rough},
      {"mask", "opacity", Spectrum(2.f), withNested},
  };
}

TEST(EnergyConservation, ParametersAboveOneAreScaledByPointNineNineOverTheMaximum) {
  for (const Case& c : cases()) {
    const std::string what = c.plugin + "." + c.key;
    Properties given, expected;
    c.extra(given);
    c.extra(expected);
    given.setColor(c.key, c.value);
    expected.setColor(c.key, c.value * (0.99f / maxComponent(c.value)));
    const size_t warningsBefore = warningCount();
    auto scaled = build(c.plugin, given);
    EXPECT_EQ(warningCount(), warningsBefore + 1) << what << ": one warning for the scaled parameter";
    auto reference = makeBSDF(c.plugin, expected);
    EXPECT_EQ(warningCount(), warningsBefore + 1) << what << ": no warning within the bound";
    expectSameBSDF(*scaled, *reference, what);
    EXPECT_TRUE(given.unreadKeys().empty()) << what;
  }
}

TEST(EnergyConservation, DisabledKeepsTheValuesAsGiven) {
  for (const Case& c : cases()) {
    const std::string what = c.plugin + "." + c.key;
    Properties kept, scaledProps;
    c.extra(kept);
    c.extra(scaledProps);
    kept.setColor(c.key, c.value);
    kept.setBool("ensureEnergyConservation", false);
    scaledProps.setColor(c.key, c.value * (0.99f / maxComponent(c.value)));
    const size_t warningsBefore = warningCount();
    auto b = build(c.plugin, kept);
    EXPECT_EQ(warningCount(), warningsBefore) << what;
    EXPECT_TRUE(kept.unreadKeys().empty()) << what << ": ensureEnergyConservation is accepted";
    const std::vector<float> fk = fingerprint(*b), fs = fingerprint(*makeBSDF(c.plugin, scaledProps));
    float largestGap = 0.f;
    for (size_t i = 0; i < fk.size(); ++i) largestGap = std::max(largestGap, std::abs(fk[i] - fs[i]));
    EXPECT_GT(largestGap, 1e-3f) << what << ": the unscaled parameter must change the BSDF";
  }
  // Exact values where the BSDF is linear in the parameter.
  Properties p;
  p.setColor("reflectance", Spectrum(2.f, 0.5f, 1.f));
  p.setBool("ensureEnergyConservation", false);
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 wi = directionFromCos(0.7f), wo = directionFromCos(0.4f, 2.f);
  EXPECT_NEAR(makeBSDF("diffuse", p)->eval(si, wi, wo, TransportMode::Radiance).x, 2.f * InvPi, 1e-6f);
  p.setBool("ensureEnergyConservation", true);
  EXPECT_NEAR(makeBSDF("diffuse", p)->eval(si, wi, wo, TransportMode::Radiance).x, 0.99f * InvPi, 1e-6f);
}

// Every BSDF accepts the key, also those without a bounded parameter.
TEST(EnergyConservation, AcceptedByWrappers) {
  Properties p;
  p.setBool("ensureEnergyConservation", false);
  p.addChild(nestedDiffuse());
  ASSERT_TRUE(build("mask", p));
  EXPECT_TRUE(p.unreadKeys().empty());
  Properties bump;
  bump.setBool("ensureEnergyConservation", true);
  bump.addChild(nestedDiffuse());
  bump.addChild(std::make_shared<ConstantTexture>(Spectrum(0.f)));
  ASSERT_TRUE(build("bumpmap", bump));
  EXPECT_TRUE(bump.unreadKeys().empty());
}

TEST(EnergyConservation, HelperScalesOnlyAboveTheBoundAndWarnsAtTheParameter) {
  Properties props("test");
  SourceLocation where;
  where.file = "scene.xml";
  where.line = 12;
  props.setFloat("albedo", 0.6f, where);
  const TexturePtr within = std::make_shared<ConstantTexture>(Spectrum(0.4f, 0.5f, 0.6f));
  EXPECT_EQ(ensureEnergyConservation(props, "albedo", within), within);  // unchanged, same object
  const TexturePtr above = std::make_shared<ConstantTexture>(Spectrum(0.4f, 0.5f, 0.6f));
  const TexturePtr scaled = ensureEnergyConservation(props, "albedo", above, 0.5f);
  EXPECT_NEAR(scaled->maximum(), 0.99f * 0.5f, 1e-6f);
  EXPECT_NEAR(scaled->eval(makeTestInteraction()).x, 0.4f * 0.99f * 0.5f / 0.6f, 1e-6f);
  EXPECT_NEAR(scaled->mean().y, 0.5f * 0.99f * 0.5f / 0.6f, 1e-6f);
  EXPECT_TRUE(scaled->isConstant());
  // Under -w the warning is an error that names the parameter's location.
  const bool saved = logConfig().warningsAreErrors;
  logConfig().warningsAreErrors = true;
  try {
    ensureEnergyConservation(props, "albedo", above, 0.5f);
    ADD_FAILURE() << "expected a LoadError under -w";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().file, "scene.xml");
    EXPECT_EQ(e.where().line, 12);
    EXPECT_NE(std::string(e.what()).find("albedo"), std::string::npos) << e.what();
  }
  logConfig().warningsAreErrors = saved;
  props.setBool("ensureEnergyConservation", false);
  EXPECT_EQ(ensureEnergyConservation(props, "albedo", above, 0.5f), above);
}

}  // namespace
