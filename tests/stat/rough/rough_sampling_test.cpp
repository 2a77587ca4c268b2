// sample() against pdf() (chi-square) and sample weights == eval * |cos| / pdf for the three
// microfacet BSDFs, over distributions x roughness x incident angle x transport mode.
#include "rough_helpers.h"

using namespace lp;
using namespace lptest;
using namespace roughtest;

namespace {

const TransportMode kModes[] = {TransportMode::Radiance, TransportMode::Importance};

// Chi-square and weight checks of one BSDF at one incident direction, in both modes. sample() and
// pdf() do not depend on the mode, so each mode gets its own seed: two independent chi2 tests.
void checkSampling(const BSDF& bsdf, const std::string& what, float cosThetaI, uint64_t seed) {
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 wi = directionFromCos(cosThetaI);
  for (TransportMode mode : kModes) {
    Chi2Options opts;
    opts.sampleCount = 100000;
    opts.testCount = kChi2Tests;
    opts.seed = seed + (mode == TransportMode::Importance ? 7919 : 0);
    // Accuracy of the expected counts (adaptive quadrature of pdf()): 1e-5 gives the same p-values
    // as 1e-7 on the narrowest lobes here, thirty times faster; the significance is unchanged.
    opts.integrationTolerance = 1e-5;
    const Chi2Result r = chi2Test(bsdfSampler(bsdf, si, wi, mode), opts);
    EXPECT_TRUE(r.passed) << what << (mode == TransportMode::Radiance ? " radiance" : " importance") << "\n"
                          << r.report;
    // The pdf integrates to the share of samples that succeed, which is at most 1.
    EXPECT_LE(r.pdfIntegral, 1.0 + 1e-3) << what;
    EXPECT_NEAR(r.pdfIntegral, 1.0 - r.failedFraction, 0.02) << what;
    const WeightCheckResult w = checkSampleWeights(bsdf, si, wi, mode, 5000, seed + 3, 1e-4);
    EXPECT_EQ(w.failures, 0) << what << ": " << w.firstFailure;
    EXPECT_GT(w.checked, 1000) << what;  // not vacuous (rough lobes lose up to half their samples below the horizon)
  }
}

void checkPlugin(const std::string& plugin, const std::string& distribution, const std::vector<float>& cosines) {
  const bool anisotropicAllowed = plugin != "roughplastic";
  uint64_t seed = 1;
  for (const Roughness& r : roughnessGrid(anisotropicAllowed)) {
    Properties props = roughProps(distribution, r);
    if (plugin == "roughconductor") props.setString("material", "Cu");
    if (plugin == "roughdielectric") props.setFloat("intIOR", 1.5f);
    const auto bsdf = makeBSDF(plugin, props);
    for (float c : cosines) checkSampling(*bsdf, describe(plugin, distribution, r, c, TransportMode::Radiance), c, seed++);
  }
}

const std::vector<float> kFront = {0.9f, 0.5f, 0.15f};
const std::vector<float> kBothSides = {0.9f, 0.5f, 0.15f, -0.9f, -0.5f, -0.15f};

TEST(RoughConductorSampling, Beckmann) { checkPlugin("roughconductor", "beckmann", kFront); }
TEST(RoughConductorSampling, GGX) { checkPlugin("roughconductor", "ggx", kFront); }
TEST(RoughConductorSampling, Phong) { checkPlugin("roughconductor", "phong", kFront); }
TEST(RoughDielectricSampling, Beckmann) { checkPlugin("roughdielectric", "beckmann", kBothSides); }
TEST(RoughDielectricSampling, GGX) { checkPlugin("roughdielectric", "ggx", kBothSides); }
TEST(RoughDielectricSampling, Phong) { checkPlugin("roughdielectric", "phong", kBothSides); }
TEST(RoughPlasticSampling, Beckmann) { checkPlugin("roughplastic", "beckmann", kFront); }
TEST(RoughPlasticSampling, GGX) { checkPlugin("roughplastic", "ggx", kFront); }
TEST(RoughPlasticSampling, Phong) { checkPlugin("roughplastic", "phong", kFront); }

// sampleVisible = false: normals from D cos (for roughdielectric with the widened roughness).
TEST(RoughSampling, WithoutVisibleNormals) {
  uint64_t seed = 500;
  for (const std::string plugin : {"roughconductor", "roughdielectric", "roughplastic"})
    for (const std::string distribution : {"beckmann", "ggx"})
      for (const Roughness& r : {Roughness{0.2f, 0.2f}, Roughness{0.1f, 0.4f}}) {
        if (plugin == "roughplastic" && r.anisotropic()) continue;
        const auto bsdf = makeBSDF(plugin, roughProps(distribution, r, /*sampleVisible=*/false));
        for (float c : {0.5f, 0.15f, -0.5f}) {
          if (c < 0.f && plugin != "roughdielectric") continue;
          checkSampling(*bsdf, describe(plugin, distribution, r, c, TransportMode::Radiance) + " sampleVisible=false",
                        c, seed++);
        }
      }
}

// Samples below the surface from the one-sided BSDFs, or from the wrong side, do not exist.
TEST(RoughSampling, OneSidedBackIsBlack) {
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 below = directionFromCos(-0.5f), above = directionFromCos(0.6f, 2.f);
  for (const std::string plugin : {"roughconductor", "roughplastic"}) {
    const auto bsdf = makeBSDF(plugin, roughProps("beckmann", {0.2f, 0.2f}));
    EXPECT_TRUE(isBlack(bsdf->eval(si, below, above, TransportMode::Radiance))) << plugin;
    EXPECT_TRUE(isBlack(bsdf->eval(si, above, below, TransportMode::Radiance))) << plugin;
    EXPECT_EQ(bsdf->pdf(si, below, above, TransportMode::Radiance), 0.f) << plugin;
    BSDFSample s;
    EXPECT_FALSE(bsdf->sample(si, below, 0.5f, Point2(0.3f, 0.6f), TransportMode::Radiance, s)) << plugin;
  }
}

}  // namespace
