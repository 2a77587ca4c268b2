// roughplastic's rough-transmittance tables: against brute-force quadrature, against a Monte
// Carlo estimate through the roughdielectric plugin (an independent code path), and the smooth
// limit 1 - F as alpha -> 0.
#include "core/bsdf/fresnel.h"
#include "core/bsdf/rough_transmittance.h"
#include "core/math/rng.h"
#include "rough_helpers.h"

using namespace lp;
using namespace lptest;
using namespace roughtest;

namespace {

const MicrofacetType kTypes[] = {MicrofacetType::Beckmann, MicrofacetType::GGX, MicrofacetType::Phong};

TEST(RoughTransmittance, TableMatchesBruteForce) {
  for (MicrofacetType type : kTypes)
    for (float alpha : {0.05f, 0.2f, 0.5f})
      for (float eta : {1.5f, 1.f / 1.5f, 1.33f}) {
        const RoughTransmittanceTable table(type, eta, alpha, alpha);
        const MicrofacetDistribution d(type, alpha, alpha);
        // roughplastic uses the curve only for light arriving from outside (eta > 1); for eta < 1
        // only the diffuse value, since the curve has a kink at the critical angle there.
        for (double c : {0.03, 0.2, 0.5, 0.77, 1.0}) {
          if (eta < 1.f) break;
          const double brute = roughTransmittance(d, eta, c, 200);
          EXPECT_NEAR(table.eval(float(c), alpha), brute, 3e-4)
              << microfacetTypeName(type) << " alpha " << alpha << " eta " << eta << " cos " << c;
        }
        EXPECT_NEAR(table.evalDiffuse(alpha), roughDiffuseTransmittance(d, eta, 200, 60), 3e-4)
            << microfacetTypeName(type) << " alpha " << alpha << " eta " << eta;
      }
}

TEST(RoughTransmittance, TexturedRoughnessInterpolates) {
  const RoughTransmittanceTable table(MicrofacetType::Beckmann, 1.5f, 0.f, 0.6f);
  EXPECT_EQ(table.alphaNodeCount(), size_t(RoughTransmittanceTable::AlphaNodes));
  for (float alpha : {0.013f, 0.17f, 0.33f, 0.6f}) {
    const MicrofacetDistribution d(MicrofacetType::Beckmann, alpha, alpha);
    for (double c : {0.1, 0.5, 0.9})
      EXPECT_NEAR(table.eval(float(c), alpha), roughTransmittance(d, 1.5f, c, 100), 1e-3) << alpha << " " << c;
    EXPECT_NEAR(table.evalDiffuse(alpha), roughDiffuseTransmittance(d, 1.5f), 1e-3) << alpha;
  }
}

// The share of power the roughdielectric plugin transmits, by sampling it in importance mode.
struct Estimate {
  double mean = 0, stdError = 0;
};
Estimate transmittedShare(const BSDF& bsdf, float cosThetaI, int n) {
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 wi = directionFromCos(cosThetaI);
  PCG32 rng(23, 5);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    BSDFSample s;
    const Point2 u(rng.nextFloat(), rng.nextFloat());
    const float uLobe = rng.nextFloat();
    if (!bsdf.sample(si, wi, uLobe, u, TransportMode::Importance, s) || s.wo.z * wi.z >= 0.f) continue;
    sum += s.weight.x;
    sum2 += double(s.weight.x) * s.weight.x;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

TEST(RoughTransmittance, QuadratureAgreesWithRoughDielectricPlugin) {
  for (const std::string& name : distributions())
    for (float alpha : {0.05f, 0.3f})
      for (float c : {0.8f, 0.3f, -0.8f, -0.3f}) {
        Properties p;
        p.setString("distribution", name);
        p.setFloat("alpha", alpha);
        p.setFloat("intIOR", 1.5f);
        p.setFloat("extIOR", 1.f);
        const auto bsdf = makeBSDF("roughdielectric", p);
        const Estimate mc = transmittedShare(*bsdf, c, 100000);
        const MicrofacetType type = name == "beckmann" ? MicrofacetType::Beckmann
                                    : name == "ggx"    ? MicrofacetType::GGX
                                                       : MicrofacetType::Phong;
        const float eta = c > 0.f ? 1.5f : 1.f / 1.5f;  // far side / light side
        const double quad = roughTransmittance(MicrofacetDistribution(type, alpha, alpha), eta, std::abs(c));
        EXPECT_NEAR(quad, mc.mean, 4.0 * mc.stdError + 1e-4) << name << " alpha " << alpha << " cos " << c;
      }
}

TEST(RoughTransmittance, SmoothLimitIsOneMinusFresnel) {
  for (MicrofacetType type : kTypes)
    for (float eta : {1.5f, 1.f / 1.5f, 1.33f}) {
      const RoughTransmittanceTable table(type, eta, 1e-3f, 1e-3f);
      for (float c : {0.2f, 0.5f, 0.9f, 1.f})
        EXPECT_NEAR(table.eval(c, 1e-3f), 1.f - fresnelDielectric(c, eta), 1e-3f)
            << microfacetTypeName(type) << " eta " << eta << " cos " << c;
      EXPECT_NEAR(table.evalDiffuse(1e-3f), 1.f - fresnelDiffuseReflectance(eta), 1e-3f)
          << microfacetTypeName(type) << " eta " << eta;
    }
  // With roughness the transmittance departs from the smooth value (so the check above is not void).
  const RoughTransmittanceTable rough(MicrofacetType::Beckmann, 1.5f, 0.3f, 0.3f);
  EXPECT_GT(std::abs(rough.eval(0.2f, 0.3f) - (1.f - fresnelDielectric(0.2f, 1.5f))), 0.02f);
}

}  // namespace
