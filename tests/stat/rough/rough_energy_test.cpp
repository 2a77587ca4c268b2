// Energy bounds, reciprocity and the transport-mode adjoint of the microfacet BSDFs, and the
// smooth limit of roughplastic.
#include "core/bsdf/fresnel.h"
#include "core/math/rng.h"
#include "rough_helpers.h"

using namespace lp;
using namespace lptest;
using namespace roughtest;

namespace {

// Mean sample weight = directional albedo integral f |cos wo| dwo (the sampler is validated by
// the chi-square tests), with its standard error.
struct Albedo {
  double mean = 0, stdError = 0;
};
Albedo albedoOf(const BSDF& bsdf, float cosThetaI, TransportMode mode, int n = 40000) {
  const AlbedoEstimate e = sampledAlbedo(bsdf, cosThetaI, mode, n);
  return {double(maxComponent(e.mean)), double(maxComponent(e.stdError))};
}

// Phong borrows Beckmann's Smith masking (Walter et al. 2007, sec. 5.2, as Mitsuba 0.6 does). The
// match is good for large exponents but not for small ones (alpha = 0.5 gives exponent 6, alpha
// >= 1 exponent 0, i.e. cosine-distributed normals): the visible-normal density then integrates
// to more than 1 and the model creates energy. By quadrature of the model (PhongExcess in
// rough_albedo_quadrature_test.cpp): roughdielectric R+T = 1.0098 at alpha 0.5, cos 0.15, and
// 1.1128 at alpha 1, cos 0.5 (measured: rough transmittance 1.078 at alpha 1, cos 0.5). A limit
// of the model, checked separately below (PhongExcessIsBounded), not a bug of the code.
bool energyConserving(const std::string& distribution, const Roughness& r) {
  return !(distribution == "phong" && r.alphaU >= 0.5f);
}

// The albedo by an estimator independent of the BSDF's sampler (uniform directions), where that
// estimator has a usable variance (broad lobes).
void expectAgreesWithUniformEstimate(const BSDF& bsdf, float c, TransportMode m, const Albedo& a, const std::string& what) {
  const AlbedoEstimate u = uniformAlbedo(bsdf, c, m, 100000);
  const double sigma = std::sqrt(a.stdError * a.stdError + sqr(maxComponent(u.stdError)));
  EXPECT_NEAR(a.mean, maxComponent(u.mean), 4.0 * sigma) << what;
}

TEST(RoughEnergy, ConductorAlbedoAtMostOne) {
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnessGrid(true)) {
      if (!energyConserving(d, r)) continue;
      Properties p = roughProps(d, r);
      p.setString("material", "none");  // F = 1: the most energy a conductor can return
      const auto bsdf = makeBSDF("roughconductor", p);
      for (float c : {0.9f, 0.5f, 0.15f})
        for (TransportMode m : {TransportMode::Radiance, TransportMode::Importance}) {
          const Albedo a = albedoOf(*bsdf, c, m);
          const std::string what = describe("roughconductor", d, r, c, m);
          EXPECT_LE(a.mean, 1.0 + 4.0 * a.stdError) << what;
          if (std::max(r.alphaU, r.alphaV) >= 0.2f) expectAgreesWithUniformEstimate(*bsdf, c, m, a, what);
          else EXPECT_GT(a.mean, 0.9) << what;  // a narrow lobe with F = 1 loses little to masking
        }
    }
}

TEST(RoughEnergy, DielectricReflectionPlusTransmissionAtMostOne) {
  // In importance mode wi is the light's side, so the integral is the scattered share of power.
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnessGrid(true)) {
      if (!energyConserving(d, r)) continue;
      const auto bsdf = makeBSDF("roughdielectric", roughProps(d, r));
      for (float c : {0.9f, 0.5f, 0.15f, -0.9f, -0.5f, -0.15f}) {
        const Albedo a = albedoOf(*bsdf, c, TransportMode::Importance);
        const std::string what = describe("roughdielectric", d, r, c, TransportMode::Importance);
        EXPECT_LE(a.mean, 1.0 + 4.0 * a.stdError) << what;
        if (std::max(r.alphaU, r.alphaV) >= 0.2f) expectAgreesWithUniformEstimate(*bsdf, c, TransportMode::Importance, a, what);
        else EXPECT_GT(a.mean, 0.9) << what;
      }
    }
}

TEST(RoughEnergy, PlasticAlbedoAtMostOne) {
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnessGrid(false)) {
      if (!energyConserving(d, r)) continue;
      for (bool nonlinear : {false, true}) {
        Properties p = roughProps(d, r);
        p.setFloat("diffuseReflectance", 1.f);
        p.setBool("nonlinear", nonlinear);
        const auto bsdf = makeBSDF("roughplastic", p);
        for (float c : {0.9f, 0.5f, 0.15f}) {
          const Albedo a = albedoOf(*bsdf, c, TransportMode::Radiance);
          const std::string what = describe("roughplastic", d, r, c, TransportMode::Radiance);
          EXPECT_LE(a.mean, 1.0 + 4.0 * a.stdError) << what;
          if (std::max(r.alphaU, r.alphaV) >= 0.2f) expectAgreesWithUniformEstimate(*bsdf, c, TransportMode::Radiance, a, what);
          else EXPECT_GT(a.mean, 0.9) << what;  // white base: only masking and the coating lose energy
        }
      }
    }
}

// The bounds were first measured. Derived by quadrature since (rough_albedo_quadrature_test.cpp):
// the largest R+T is 1.0098 at alpha 0.5, within 1.02, and 1.1128 at alpha 1 (cos 0.5), above
// 1.1: there this check holds only within its 4-sigma margin (the estimate is 1.105 +- 0.009).
TEST(RoughEnergy, PhongExcessIsBounded) {
  for (float alpha : {0.5f, 1.f}) {
    const auto bsdf = makeBSDF("roughdielectric", roughProps("phong", {alpha, alpha}));
    for (float c : {0.9f, 0.5f, 0.15f, -0.5f}) {
      const Albedo a = albedoOf(*bsdf, c, TransportMode::Importance);
      EXPECT_LE(a.mean, (alpha < 1.f ? 1.02 : 1.1) + 4.0 * a.stdError) << "phong alpha " << alpha << " cos " << c;
    }
  }
}

// Pairs (wi, wo) with wi uniform on the upper hemisphere and wo sampled from the BSDF, so that
// the pairs lie in the lobes even for narrow ones.
std::vector<std::pair<Vec3, Vec3>> directionPairs(const BSDF& bsdf, int count = 200) {
  const SurfaceInteraction si = makeTestInteraction();
  PCG32 rng(17, 3);
  std::vector<std::pair<Vec3, Vec3>> pairs;
  for (int attempt = 0; attempt < 100 * count && int(pairs.size()) < count; ++attempt) {
    const Vec3 a = warp::squareToUniformHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
    BSDFSample s;
    const Point2 u(rng.nextFloat(), rng.nextFloat());
    if (a.z > 0.05f && bsdf.sample(si, a, rng.nextFloat(), u, TransportMode::Radiance, s) && std::abs(s.wo.z) > 0.05f)
      pairs.push_back({a, s.wo});
  }
  return pairs;
}

TEST(RoughReciprocity, ConductorAndPlasticAreSymmetric) {
  const SurfaceInteraction si = makeTestInteraction();
  for (const std::string plugin : {"roughconductor", "roughplastic"})
    for (const std::string& d : distributions())
      for (const Roughness& r : roughnessGrid(plugin == "roughconductor")) {
        const auto bsdf = makeBSDF(plugin, roughProps(d, r));
        int nonZero = 0;
        for (const auto& [a, b] : directionPairs(*bsdf)) {
          const Spectrum fab = bsdf->eval(si, a, b, TransportMode::Radiance);
          const Spectrum fba = bsdf->eval(si, b, a, TransportMode::Radiance);
          for (int i = 0; i < 3; ++i) EXPECT_NEAR(fab[i], fba[i], 1e-4f * std::max(fab[i], 1e-3f)) << plugin << " " << d;
          nonZero += maxComponent(fab) > 0.f;
        }
        EXPECT_GT(nonZero, 150) << plugin << " " << d;
      }
}

// The adjoint: f in radiance mode at (wi, wo) is the physical BSDF for light from wo, which is
// what importance mode returns at (wo, wi). And the generalised reciprocity of refraction
// (Veach's thesis, eq. 5.14): f_imp(wi, wo) / eta_wo^2 = f_imp(wo, wi) / eta_wi^2.
TEST(RoughReciprocity, DielectricAdjointAndEtaSquared) {
  const SurfaceInteraction si = makeTestInteraction();
  const float intIOR = 1.5f;
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnessGrid(true)) {
      Properties p = roughProps(d, r);
      p.setFloat("intIOR", intIOR);
      p.setFloat("extIOR", 1.f);
      const auto bsdf = makeBSDF("roughdielectric", p);
      int transmitted = 0;
      for (const auto& [a, b] : directionPairs(*bsdf)) {
        const float rad = bsdf->eval(si, a, b, TransportMode::Radiance).x;
        const float impAB = bsdf->eval(si, a, b, TransportMode::Importance).x;
        const float impBA = bsdf->eval(si, b, a, TransportMode::Importance).x;
        EXPECT_NEAR(rad, impBA, 1e-4f * std::max(rad, 1e-3f)) << d;
        const float etaA = a.z > 0.f ? 1.f : intIOR, etaB = b.z > 0.f ? 1.f : intIOR;
        EXPECT_NEAR(impAB / (etaB * etaB), impBA / (etaA * etaA), 1e-4f * std::max(impAB, 1e-3f)) << d;
        transmitted += (a.z * b.z < 0.f && rad > 0.f);
      }
      EXPECT_GT(transmitted, 50) << d;
    }
}

// For alpha -> 0, roughplastic's diffuse part tends to Mitsuba's smooth plastic:
// Rd / (1 - Fdr(1/eta)) (1 - F(cos_i)) (1 - F(cos_o)) / (pi eta^2).
TEST(RoughPlastic, SmoothLimitOfTheDiffuseLayer) {
  Properties p;
  p.setFloat("alpha", 1e-3f);
  p.setFloat("intIOR", 1.5f);
  p.setFloat("extIOR", 1.f);
  p.setColor("diffuseReflectance", Spectrum(0.2f, 0.5f, 0.8f));
  const auto bsdf = makeBSDF("roughplastic", p);
  const SurfaceInteraction si = makeTestInteraction();
  const float eta = 1.5f, Fdr = fresnelDiffuseReflectance(1.f / eta);
  PCG32 rng(29, 1);
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = warp::squareToCosineHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
    const Vec3 b = warp::squareToCosineHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
    if (a.z < 0.05f || b.z < 0.05f) continue;
    if (glm::dot(glm::normalize(a + b), Vec3(0, 0, 1)) > 0.99f) continue;  // keep off the specular peak
    const Spectrum f = bsdf->eval(si, a, b, TransportMode::Radiance);
    const float shape = (1.f - fresnelDielectric(a.z, eta)) * (1.f - fresnelDielectric(b.z, eta)) * InvPi / (eta * eta);
    EXPECT_NEAR(f.y, 0.5f / (1.f - Fdr) * shape, 2e-3f * f.y);
  }
}

}  // namespace
