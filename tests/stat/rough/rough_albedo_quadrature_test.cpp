// Directional albedos of the microfacet BSDFs by deterministic quadrature, and the Phong excess
// bound of rough_energy_test.cpp derived instead of measured.
//
// Albedo: A(wi) = integral of f(wi, wo) |cos wo| dwo over the sphere, computed for
//   - the [W07] reference of microfacet_reference.h  -> A_ref
//   - the plugin's eval()                             -> A_eval
// with the product Gauss-Legendre rule of stat/common/sphere_quadrature.h, and compared with the
// mean sample weight (what a renderer's estimator averages) -> A_mc +- sigma.
// The microfacet lobes are integrated over their microfacet normal m instead of wo: wo(m) is the
// mirror or refracted direction of wi about m, and dwo = J dm with J = 4 |wo.m| for reflection
// ([W07] eq. 14) and J = (eta_i wi.m + eta_o wo.m)^2 / (eta_o^2 |wo.m|) for refraction (eq. 17;
// eta_i on wi's side). Each wo of a lobe has exactly one m with m.z > 0 facing wi, so this is
// only a change of variables, but in m every lobe is D's: centred on the normal with width alpha
// whatever the incidence, which the rule's lobe-aligned rows resolve. (Over wo the transmitted
// lobe's width changes with the angle, and no fixed rule fits it.) Smooth parts without facets
// (roughplastic's base) are integrated over wo with rows uniform in cos.
// Checks:
//   quadrature converged: A_ref at the rule and at twice its resolution agree to 0.1%; the
//   refined value is the reference and the difference bounds its error;
//   A_eval = A_ref to 1e-4 relative (the point-value tolerance, now over the whole sphere; the
//   same nodes, so the quadrature error cancels);
//   |A_mc - A_ref| <= 4 sigma + the quadrature error (statistical, plus the quadrature's
//   accuracy), and never more than 1% of A_ref; the sample count grows until 4 sigma is below
//   0.8% of A_ref.
//
// Broken variant this rejects: roughconductor's sample() and pdf() leaving out the directions
// within cos 0.2 of the horizon, consistently (sample() returns false there, pdf() 0). Weights
// still equal eval |cos| / pdf, the chi-square tests see a consistent sampler, eval is
// untouched; only the mean weight falls short. This test printed "roughconductor beckmann
// alpha=(0.05, 0.05) cos_i=0.3 radiance: albedo 0.81655: mean weight 0.768875 +- 0.000598,
// quadrature 0.81655" (23 of 24 cases failed; the existing ConductorAlbedoAtMostOne saw it only
// where its uniform-direction estimate applies, alpha >= 0.2).
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "microfacet_reference.h"
#include "rough_helpers.h"
#include "stat/common/sphere_quadrature.h"
#include <iostream>
#include <sstream>

using namespace lp;
using namespace lptest;
using namespace roughtest;
namespace ref = lptest::microfacetref;

namespace {

ref::V3 toRef(const Vec3& v) { return {double(v.x), double(v.y), double(v.z)}; }

const SphereRule kRule{12, 12, 8, 96};
const SphereRule kFineRule = kRule.doubled();

using Pair = std::function<double(const Vec3& wi, const Vec3& wo)>;

// How a part of the albedo is integrated: over wo about an axis, or over the microfacet normal of
// a reflection or refraction (see the header).
enum class Map { Direct, Reflection, Refraction };

struct Part {
  Map map;
  double width;             // alpha for the facet maps; the lobe's width over wo for Direct
  Pair reference, eval;
  double etaNear = 1.0, etaFar = 1.0;  // Refraction: indices on wi's side and on the other
  Vec3 axis{0.f, 0.f, 1.f};           // Direct only
};

// The integral of g(wi, wo) |wo.z| over the part's directions.
double integratePart(const Part& part, const Vec3& wi, const Pair& g, const SphereRule& rule) {
  if (part.map == Map::Direct)
    return integrateSphere([&](const Vec3& wo) { return g(wi, wo) * std::abs(wo.z); }, part.axis, part.width, rule);
  const Vec3d i(wi);
  return integrateSphere(
      [&](const Vec3& mf) {
        const Vec3d m(mf);
        const double im = glm::dot(i, m);
        if (m.z <= 0.0 || im * i.z <= 0.0) return 0.0;  // only facets that face wi
        Vec3d o;
        double jacobian;
        if (part.map == Map::Reflection) {
          o = 2.0 * im * m - i;
          jacobian = 4.0 * std::abs(glm::dot(o, m));
          if (o.z * i.z <= 0.0) return 0.0;
        } else {
          const double r = part.etaNear / part.etaFar, c = std::abs(im);
          const double sin2T = r * r * (1.0 - c * c);
          if (sin2T >= 1.0) return 0.0;  // total internal reflection at this facet
          const Vec3d n = im > 0.0 ? m : -m;  // the facet normal on wi's side
          o = -r * i + (r * c - std::sqrt(1.0 - sin2T)) * n;
          const double om = glm::dot(o, m), denom = part.etaNear * im + part.etaFar * om;
          jacobian = denom * denom / (part.etaFar * part.etaFar * std::abs(om));
          if (o.z * i.z >= 0.0) return 0.0;
        }
        const Vec3 wo(glm::normalize(o));
        return g(wi, wo) * std::abs(double(wo.z)) * jacobian;
      },
      Vec3(0.f, 0.f, 1.f), part.width, rule);
}

struct Case {
  std::string what;
  std::shared_ptr<const BSDF> bsdf;  // for the mean sample weight
  float cosI;
  TransportMode mode;
  int channel;
  std::vector<Part> parts;
};

// The mean sample weight with 100000 samples, and more (up to 16 times) until 4 sigma is below
// 0.8% of `target`.
AlbedoEstimate meanWeight(const BSDF& bsdf, float cosI, TransportMode mode, int channel, double target) {
  int64_t n = 100000;
  AlbedoEstimate e = sampledAlbedo(bsdf, cosI, mode, n);
  const double ratio = 4.0 * e.stdError[channel] / (0.008 * target);
  if (ratio > 1.0) {
    n = std::min<int64_t>(int64_t(n * ratio * ratio * 1.2) + 1, 16 * n);
    e = sampledAlbedo(bsdf, cosI, mode, n);
  }
  return e;
}

// Returns |A_mc - A_ref| / A_ref, for the record.
double check(const Case& c) {
  const Vec3 wi = directionFromCos(c.cosI);  // the direction sampledAlbedo uses
  double aRef = 0.0, aRefFine = 0.0, aEval = 0.0;
  for (const Part& part : c.parts) {
    aRef += integratePart(part, wi, part.reference, kRule);
    aRefFine += integratePart(part, wi, part.reference, kFineRule);
    aEval += integratePart(part, wi, part.eval, kRule);
  }
  const AlbedoEstimate mc = meanWeight(*c.bsdf, c.cosI, c.mode, c.channel, aRef);
  const double aMC = mc.mean[c.channel], sigma = mc.stdError[c.channel];
  // The refined rule's value is the reference; the change from the base rule bounds its error
  // (both converge as a power of the node spacing, the refined one at least twice as fast).
  const double quadratureError = std::abs(aRefFine - aRef);
  std::ostringstream what;
  what << c.what << ": albedo " << aRefFine;
  EXPECT_LT(quadratureError, 1e-3 * aRefFine) << what.str() << ": the quadrature has not converged";
  EXPECT_NEAR(aEval, aRef, 1e-4 * aRef) << what.str() << ": eval integrates to " << aEval << ", [W07] to " << aRef;
  EXPECT_NEAR(aMC, aRefFine, std::min(4.0 * sigma + quadratureError, 0.01 * aRefFine))
      << what.str() << ": mean weight " << aMC << " +- " << sigma << ", quadrature " << aRefFine;
  EXPECT_LT(4.0 * sigma, 0.01 * aRefFine) << what.str() << ": too few samples for a 1% comparison";
  return std::abs(aMC - aRefFine) / aRefFine;
}

void printGap(const char* what, double gap) {
  std::cout << what << ": largest |mean weight - quadrature| / quadrature " << gap << "\n";
}

Pair evalOf(std::shared_ptr<const BSDF> bsdf, TransportMode mode, int channel) {
  return [bsdf, mode, channel](const Vec3& wi, const Vec3& wo) {
    return double(bsdf->eval(makeTestInteraction(), wi, wo, mode)[channel]);
  };
}

const float kCosines[] = {0.8f, 0.3f, 0.1f};

ref::Distribution refDistribution(const std::string& d, const Roughness& r) { return {d, r.alphaU, r.alphaV}; }

std::vector<Roughness> roughnesses(bool anisotropic) {
  std::vector<Roughness> r = {{0.05f, 0.05f}, {0.3f, 0.3f}};
  if (anisotropic) r.push_back({0.1f, 0.4f});
  return r;
}

TEST(RoughAlbedoQuadrature, Conductor) {
  double gap = 0.0;
  Spectrum eta, k;
  ASSERT_TRUE(lookupConductor("Au", eta, k));
  const int ch = 1;
  const std::complex<double> n(eta[ch], k[ch]);
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnesses(d != "phong")) {
      Properties p = roughProps(d, r);
      p.setString("material", "Au");
      p.setFloat("extEta", 1.f);
      const auto bsdf = makeBSDF("roughconductor", p);
      const ref::Distribution rd = refDistribution(d, r);
      const Pair reference = [rd, n](const Vec3& a, const Vec3& b) {
        return ref::reflection(rd, toRef(b), toRef(a),
                               [&](double cosH) { return fresnelref::byAmplitudes(cosH, n).unpolarised(); });
      };
      for (float c : kCosines) {
        const Part part{Map::Reflection, std::max(r.alphaU, r.alphaV), reference, evalOf(bsdf, TransportMode::Radiance, ch)};
        gap = std::max(gap, check({describe("roughconductor", d, r, c, TransportMode::Radiance), bsdf, c,
                                   TransportMode::Radiance, ch, {part}}));
      }
    }
  printGap("roughconductor", gap);
}

// roughdielectric (interior index eta, exterior 1) as reflection and refraction parts at wi, in
// one transport mode: [W07] for light from i to o, with i = wo in radiance mode and i = wi in
// importance mode (see microfacet_point_values_test.cpp).
std::vector<Part> dielectricParts(const ref::Distribution& rd, double alpha, double eta,
                                  std::shared_ptr<const BSDF> bsdf, TransportMode mode, const Vec3& wi) {
  auto physical = [rd, eta](const Vec3& i, const Vec3& o) {  // light from i to o
    const double etaI = i.z > 0.f ? 1.0 : eta, etaO = o.z > 0.f ? 1.0 : eta;
    if (i.z * o.z > 0.f)
      return ref::reflection(rd, toRef(i), toRef(o),
                             [&](double cosH) { return ref::fresnelDielectric(cosH, etaI, etaI == 1.0 ? eta : 1.0); });
    return ref::refraction(rd, toRef(i), toRef(o), etaI, etaO);
  };
  const Pair reference = mode == TransportMode::Importance
                             ? Pair([=](const Vec3& a, const Vec3& b) { return physical(a, b); })
                             : Pair([=](const Vec3& a, const Vec3& b) { return physical(b, a); });
  const double near = wi.z > 0.f ? 1.0 : eta, far = wi.z > 0.f ? eta : 1.0;
  return {{Map::Reflection, alpha, reference, evalOf(bsdf, mode, 1)},
          {Map::Refraction, alpha, reference, evalOf(bsdf, mode, 1), near, far}};
}

TEST(RoughAlbedoQuadrature, DielectricReflectionPlusTransmission) {
  double gap = 0.0;
  const double eta = 1.5;
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnesses(d != "phong")) {
      Properties p = roughProps(d, r);
      p.setFloat("intIOR", eta);
      p.setFloat("extIOR", 1.f);
      const auto bsdf = makeBSDF("roughdielectric", p);
      const ref::Distribution rd = refDistribution(d, r);
      for (float c : {0.8f, 0.3f, -0.8f, -0.3f})
        for (TransportMode m : {TransportMode::Importance, TransportMode::Radiance}) {
          // Radiance mode differs only by eta^2 on the transmitted part: two angles suffice.
          if (m == TransportMode::Radiance && (c == 0.8f || c == -0.3f)) continue;
          const auto parts = dielectricParts(rd, std::max(r.alphaU, r.alphaV), eta, bsdf, m, directionFromCos(c));
          gap = std::max(gap, check({describe("roughdielectric", d, r, c, m), bsdf, c, m, 1, parts}));
        }
    }
  printGap("roughdielectric", gap);
}

// roughplastic with a grey base: the coating from [W07] over its facet normals, and the diffuse
// layer (rough transmittance tables, no closed form) from the plugin with its coating switched
// off (specularReflectance 0) over rows uniform in cos about the normal. The plugin's eval is
// split the same way (coating = the plugin with a black base, base = the rest).
TEST(RoughAlbedoQuadrature, PlasticCoatingAndBase) {
  double gap = 0.0;
  const double eta = 1.49;
  for (const std::string& d : distributions())
    for (const Roughness& r : roughnesses(false))
      for (float base : {0.5f}) {
        Properties p = roughProps(d, r);
        p.setFloat("intIOR", eta);
        p.setFloat("extIOR", 1.f);
        p.setFloat("diffuseReflectance", base);
        const auto bsdf = makeBSDF("roughplastic", p);
        p.setFloat("diffuseReflectance", 0.f);
        const auto coating = makeBSDF("roughplastic", p);
        p.setFloat("diffuseReflectance", base);
        p.setFloat("specularReflectance", 0.f);
        const auto baseOnly = makeBSDF("roughplastic", p);
        const ref::Distribution rd = refDistribution(d, r);
        const Pair reference = [rd, eta](const Vec3& a, const Vec3& b) {
          return ref::reflection(rd, toRef(b), toRef(a), [&](double cosH) { return ref::fresnelDielectric(cosH, 1.0, eta); });
        };
        const TransportMode m = TransportMode::Radiance;
        for (float c : kCosines) {
          std::vector<Part> parts = {{Map::Reflection, r.alphaU, reference, evalOf(coating, m, 1)}};
          if (base > 0.f) {
            const Pair whole = evalOf(bsdf, m, 1), top = evalOf(coating, m, 1);
            parts.push_back({Map::Direct, 1.0, evalOf(baseOnly, m, 1),
                             [whole, top](const Vec3& a, const Vec3& b) { return whole(a, b) - top(a, b); }});
          }
          gap = std::max(gap, check({describe("roughplastic", d, r, c, m) + " base " + std::to_string(base), bsdf, c, m, 1, parts}));
        }
      }
  printGap("roughplastic", gap);
}

// rough_energy_test.cpp's PhongExcessIsBounded caps roughdielectric's R + T (importance mode: the
// scattered share of the power arriving from wi) for Phong by 1.02 at alpha 0.5 and by 1.1 at
// alpha 1, numbers first measured by Monte Carlo. Here R + T of the [W07] reference is computed
// by quadrature at the same angles (and the plugin's eval agrees with it, as above).
// Why it can exceed 1: with the Jacobians above, R + T = integral of D(m) G1(i, m) |i.m| / |i.n|
// [F G1(o_r, m) + (1 - F) G1(o_t, m)] dm <= V(i) = integral of D(m) G1(i, m) max(0, i.m) dm / |i.n|,
// the normalisation of the visible normals, which is exactly 1 when G1 is the Smith function of
// D (Heitz 2014, eq. 18) but not for Phong, which borrows Beckmann's G1. V is printed beside.
// Derived (quadrature, and the long Monte Carlo estimate agrees within 2 sigma): R + T peaks at
// 1.0098 for alpha 0.5 (cos_i 0.15), inside the 1.02 bound, and at 1.1128 for alpha 1
// (cos_i 0.5), ABOVE the 1.1 bound. PhongExcessIsBounded passes there only by its margin: its
// 40000-sample estimate (its seed) is 1.1050 +- 0.0089 and it allows 1.1 + 4 sigma. Its bound is
// left as it is (tolerances are not loosened here); these values are what it approximates.
//
// Broken variant this rejects: the Phong exponent 2 / alpha^2 without the - 2 of [W07] sec. 5.2
// (8 instead of 6 at alpha 0.5): eval then no longer integrates to the reference's R + T; the
// test printed "The difference between rtEval and rt is 0.0035777..., which exceeds 1e-4 * rt"
// (alpha 0.5, cos_i 0.9; rtEval 0.992741, rt 0.989163), and the mean weight missed too.
TEST(PhongExcess, ReflectionPlusTransmissionByQuadrature) {
  // PhongExcessIsBounded's material: roughdielectric's default indices, bk7 in air.
  float bk7 = 0.f, air = 0.f;
  ASSERT_TRUE(lookupIOR("bk7", bk7) && lookupIOR("air", air));
  const double eta = double(bk7) / double(air);
  for (double alpha : {0.5, 1.0}) {
    const ref::Distribution rd{"phong", alpha, alpha};
    const auto bsdf = makeBSDF("roughdielectric", roughProps("phong", {float(alpha), float(alpha)}));
    double largest = 0.0;
    for (float c : {0.9f, 0.5f, 0.15f, -0.5f}) {
      const Vec3 wi = directionFromCos(c);
      const ref::V3 i = toRef(wi);
      const double v = integrateSphere(
          [&](const Vec3& m) {
            const ref::V3 mm = toRef(m);
            return rd.D(mm) * rd.G1(i, mm) * std::abs(ref::dot(i, mm)) / std::abs(i.z);
          },
          Vec3(0, 0, 1), alpha, kFineRule);
      double rt = 0.0, rtFine = 0.0, rtEval = 0.0;
      for (const Part& part : dielectricParts(rd, alpha, eta, bsdf, TransportMode::Importance, wi)) {
        rt += integratePart(part, wi, part.reference, kRule);
        rtFine += integratePart(part, wi, part.reference, kFineRule);
        rtEval += integratePart(part, wi, part.eval, kRule);
      }
      const std::string what = "phong alpha " + std::to_string(alpha) + " cos_i " + std::to_string(c);
      const double quadratureError = std::abs(rtFine - rt);
      EXPECT_LT(quadratureError, 1e-3 * rtFine) << what << ": the quadrature has not converged";
      EXPECT_NEAR(rtEval, rt, 1e-4 * rt) << what;
      EXPECT_LE(rtFine, v + quadratureError) << what << ": R + T above the visible-normal normalisation";
      const AlbedoEstimate mc = meanWeight(*bsdf, c, TransportMode::Importance, 1, rtFine);
      EXPECT_NEAR(mc.mean.y, rtFine, 4.0 * mc.stdError.y + quadratureError) << what;
      std::cout << what << ": R + T " << rtFine << " (mean weight " << mc.mean.y << " +- " << mc.stdError.y << "), V "
                << v << "\n";
      largest = std::max(largest, rtFine);
    }
    // The derived maxima (at cos_i 0.15 and 0.5), to the quadrature's accuracy.
    EXPECT_NEAR(largest, alpha < 1.0 ? 1.0098 : 1.1128, 2e-4) << "alpha " << alpha;
    if (alpha < 1.0) {
      EXPECT_LE(largest, 1.02) << "PhongExcessIsBounded's bound at alpha 0.5";
    }
  }
}

}  // namespace
