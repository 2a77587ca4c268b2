// eval() of roughconductor, roughdielectric (reflection and refraction, both sides, both transport
// modes) and roughplastic (its specular layer) at fixed and sampled direction pairs, against the
// formulas of Walter et al. 2007 written out again in microfacet_reference.h. The sample-weight
// checks elsewhere compare eval * |cos| / pdf with the weight, which is computed the same way, so
// they cannot see an error shared by eval and pdf; this pins eval itself.
//
// Transport modes (core/bsdf/bsdf.h): in radiance mode light arrives along wo and leaves along wi,
// so f_rad(wi, wo) = f(i = wo, o = wi); importance mode is its adjoint, f_imp(wi, wo) = f(i = wi,
// o = wo). Reflection is symmetric; refraction is not (the eta_o^2 of [W07 eq. 21]).
//
// Tolerance 1e-4 relative: the plugins evaluate in float. The float half vector carries ~1e-7
// of error in its tangential components, which D amplifies by the exponent's slope (2 tan^2 /
// alpha^2 below 15 for the values compared), a few 1e-6; everything else is a few ulps. The
// largest error measured is 3.4e-5 (roughdielectric, eta 2.4, from inside near the critical
// angle) and 2e-6 elsewhere; pairs even nearer the critical angle are left out (see
// nearCriticalAngle). Values below 1e-3 of the lobe's peak are compared absolutely to 1e-4 of
// the peak (float exp underflows far out on narrow Beckmann lobes; those values are invisible).
// Phong of small roughness once missed this by far (6.1e-4 at alpha 0.02): its D took pow(m.z,
// e), which multiplies the few-ulp error of the float m.z near 1 by e = 2 / alpha^2 - 2; it now
// takes the exponent from the tangential components (microfacet.cpp).
//
// Broken variant this rejects: roughconductor's Fresnel term taken at cos(theta_h) = h.z instead
// of wi.h (the angle of the half vector to the normal instead of the angle of incidence on the
// facet). The product stays symmetric in wi and wo and pdf() and sample() do not use F, so
// every existing roughconductor test passed with it (sampling, weights, reciprocity, energy with
// F = 1); this test printed "roughconductor ggx alpha 0.2 Au radiance: f 0.16822 but [W07] gives
// 0.167754 (reflection)" and 611 more.
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "microfacet_reference.h"
#include "rough_helpers.h"
#include <iostream>
#include <sstream>

using namespace lp;
using namespace lptest;
using namespace roughtest;
namespace ref = lptest::microfacetref;

namespace {

ref::V3 toRef(const Vec3& v) { return {double(v.x), double(v.y), double(v.z)}; }

// The largest |f - reference| / scale over a test, printed for the record.
double& largestError() {
  static double e = 0.0;
  return e;
}
void printLargestError(const char* what) {
  std::cout << what << ": largest relative error " << largestError() << "\n";
  largestError() = 0.0;
}

struct Config {
  std::string distribution;
  Roughness r;
};

std::vector<Config> configs(bool anisotropic) {
  std::vector<Config> c;
  for (const std::string& d : distributions())
    for (const Roughness& r : {Roughness{0.02f, 0.02f}, Roughness{0.05f, 0.05f}, Roughness{0.2f, 0.2f}, Roughness{0.6f, 0.6f}, Roughness{1.f, 1.f},
                               Roughness{0.1f, 0.4f}}) {
      if (r.anisotropic() && (!anisotropic || d == "phong")) continue;  // the reference's Phong is isotropic
      c.push_back({d, r});
    }
  return c;
}

// Direction pairs: fixed ones (incident cosines down to grazing, both sides when twoSided) with
// outgoing directions sampled from the BSDF (in the lobes) and uniform on the sphere.
std::vector<std::pair<Vec3, Vec3>> pairsFor(const BSDF& bsdf, bool twoSided) {
  const SurfaceInteraction si = makeTestInteraction();
  std::vector<std::pair<Vec3, Vec3>> pairs;
  PCG32 rng(3, 11);
  for (float c : {0.97f, 0.7f, 0.4f, 0.15f, -0.9f, -0.5f, -0.2f}) {
    if (c < 0.f && !twoSided) continue;
    const Vec3 wi = directionFromCos(c, 0.4f);
    for (int k = 0; k < 60; ++k) {
      BSDFSample s;
      const float uLobe = rng.nextFloat();
      const Point2 u(rng.nextFloat(), rng.nextFloat());
      if (bsdf.sample(si, wi, uLobe, u, TransportMode::Radiance, s)) pairs.push_back({wi, s.wo});
      pairs.push_back({wi, warp::squareToUniformSphere(Point2(rng.nextFloat(), rng.nextFloat()))});
    }
  }
  return pairs;
}

// Pairs of a dielectric (interior index eta) where light meets the facet within 0.1 of grazing
// on the far side of the microfacet: there F has a square-root edge at the critical angle and
// 1 - F is proportional to that far cosine cos_t, so the float half vector's error (1e-7) makes
// a relative error of about 6e-7 / cos_t^2 in the refracted part, 6e-5 at cos_t = 0.1. The
// reference (in double) is exact there; the plugins cannot be in float. Such pairs are left out
// and counted.
bool nearCriticalAngle(const Vec3& wi, const Vec3& wo, double eta) {
  if (eta == 1.0) return false;
  const ref::V3 i = toRef(wi), o = toRef(wo);
  const ref::V3 inside = wi.z < 0.f ? i : o;
  if (inside.z >= 0.0) return false;  // reflection outside: no critical angle
  const ref::V3 outside = wi.z < 0.f ? o : i;
  // The facet normal: the mirror half vector, or [W07 eq. 16] for refraction.
  const ref::V3 h = wi.z * wo.z > 0.f ? ref::normalized(i + o) : ref::normalized(outside + eta * inside);
  const double c = std::abs(ref::dot(inside, h)), sin2T = (1.0 - c * c) * eta * eta;
  return sin2T < 1.0 && std::sqrt(1.0 - sin2T) < 0.1;
}

// Compares eval with a reference function for every pair; returns how many pairs had a non-zero
// reference value (so that a vacuous comparison is noticed).
template <typename Reference>
int compare(const BSDF& bsdf, const std::vector<std::pair<Vec3, Vec3>>& pairs, TransportMode mode, int channel,
            const std::string& what, Reference reference, double dielectricEta = 1.0) {
  const SurfaceInteraction si = makeTestInteraction();
  double peak = 0.0;
  for (const auto& [wi, wo] : pairs) peak = std::max(peak, std::abs(reference(wi, wo)));
  int nonZero = 0, failures = 0, skipped = 0;
  for (const auto& [wi, wo] : pairs) {
    if (std::abs(wi.z) < 1e-3f || std::abs(wo.z) < 1e-3f) continue;
    if (nearCriticalAngle(wi, wo, dielectricEta)) {
      ++skipped;
      continue;
    }
    const double expected = reference(wi, wo);
    const double f = bsdf.eval(si, wi, wo, mode)[channel];
    nonZero += expected > 1e-3 * peak;
    const double scale = std::max(std::abs(expected), 1e-3 * peak);
    if (!(std::abs(f - expected) <= 1e-4 * scale) && failures++ < 3)
      ADD_FAILURE() << what << (mode == TransportMode::Radiance ? " radiance" : " importance") << ": f " << f
                    << " but [W07] gives " << expected << (wi.z * wo.z < 0.f ? " (refraction)" : " (reflection)")
                    << " at wi (" << wi.x << ", " << wi.y << ", " << wi.z << "), wo (" << wo.x << ", " << wo.y
                    << ", " << wo.z << ")";
    largestError() = std::max(largestError(), std::abs(f - expected) / scale);
  }
  EXPECT_LT(skipped, int(pairs.size()) / 10) << what << ": too many pairs near the critical angle";
  return nonZero;
}

Properties withRoughness(const Config& c) {
  Properties p;
  p.setString("distribution", c.distribution);
  if (c.r.anisotropic()) {
    p.setFloat("alphaU", c.r.alphaU);
    p.setFloat("alphaV", c.r.alphaV);
  } else {
    p.setFloat("alpha", c.r.alphaU);
  }
  return p;
}

std::string label(const std::string& plugin, const Config& c, const std::string& extra) {
  std::ostringstream os;
  os << plugin << " " << c.distribution << " alpha " << c.r.alphaU;
  if (c.r.anisotropic()) os << "/" << c.r.alphaV;
  return os.str() + " " + extra;
}

TEST(MicrofacetPointValues, RoughConductor) {
  for (const char* material : {"Au", "Cu"}) {
    Spectrum eta, k;
    ASSERT_TRUE(lookupConductor(material, eta, k));
    for (const Config& c : configs(true)) {
      Properties p = withRoughness(c);
      p.setString("material", material);
      p.setFloat("extEta", 1.f);
      const auto bsdf = makeBSDF("roughconductor", p);
      const ref::Distribution d{c.distribution, c.r.alphaU, c.r.alphaV};
      const auto pairs = pairsFor(*bsdf, false);
      for (int ch = 0; ch < 3; ++ch) {
        const std::complex<double> n(eta[ch], k[ch]);
        auto reference = [&](const Vec3& wi, const Vec3& wo) {
          return ref::reflection(d, toRef(wo), toRef(wi),
                                 [&](double cosH) { return fresnelref::byAmplitudes(cosH, n).unpolarised(); });
        };
        for (TransportMode m : {TransportMode::Radiance, TransportMode::Importance})
          EXPECT_GT(compare(*bsdf, pairs, m, ch, label("roughconductor", c, material), reference), 150);
      }
    }
  }
  printLargestError("roughconductor");
}

TEST(MicrofacetPointValues, RoughDielectricReflectionAndRefraction) {
  for (double eta : {1.5, 1.33, 2.4})
    for (const Config& c : configs(true)) {
      Properties p = withRoughness(c);
      p.setFloat("intIOR", eta);
      p.setFloat("extIOR", 1.f);
      const auto bsdf = makeBSDF("roughdielectric", p);
      const ref::Distribution d{c.distribution, c.r.alphaU, c.r.alphaV};
      // The index on a direction's side of the interface, and on the far side.
      auto side = [eta](const Vec3& w) { return w.z > 0.f ? 1.0 : eta; };
      auto far = [eta](const Vec3& w) { return w.z > 0.f ? eta : 1.0; };
      // Light from i to o: reflection or refraction as the sides say.
      auto physical = [&](const Vec3& i, const Vec3& o) {
        if (i.z * o.z > 0.f)
          return ref::reflection(d, toRef(i), toRef(o),
                                 [&](double cosH) { return ref::fresnelDielectric(cosH, side(i), far(i)); });
        return ref::refraction(d, toRef(i), toRef(o), side(i), side(o));
      };
      const auto pairs = pairsFor(*bsdf, true);
      std::ostringstream what;
      what << "eta " << eta;
      int transmitted = 0;
      for (const auto& [wi, wo] : pairs) transmitted += wi.z * wo.z < 0.f && physical(wo, wi) > 0.0;
      EXPECT_GT(transmitted, 100) << label("roughdielectric", c, what.str());
      EXPECT_GT(compare(*bsdf, pairs, TransportMode::Radiance, 0, label("roughdielectric", c, what.str()),
                        [&](const Vec3& wi, const Vec3& wo) { return physical(wo, wi); }, eta),
                250);
      EXPECT_GT(compare(*bsdf, pairs, TransportMode::Importance, 0, label("roughdielectric", c, what.str()),
                        [&](const Vec3& wi, const Vec3& wo) { return physical(wi, wo); }, eta),
                250);
    }
  printLargestError("roughdielectric");
}

// roughplastic with a black base is its specular coating alone: F(wi.h) D G / (4 cos_i cos_o).
TEST(MicrofacetPointValues, RoughPlasticSpecularLayer) {
  for (double eta : {1.49, 1.7})
    for (const Config& c : configs(false)) {
      Properties p = withRoughness(c);
      p.setFloat("intIOR", eta);
      p.setFloat("extIOR", 1.f);
      p.setFloat("diffuseReflectance", 0.f);
      const auto bsdf = makeBSDF("roughplastic", p);
      const ref::Distribution d{c.distribution, c.r.alphaU, c.r.alphaV};
      auto reference = [&](const Vec3& wi, const Vec3& wo) {
        return ref::reflection(d, toRef(wo), toRef(wi), [&](double cosH) { return ref::fresnelDielectric(cosH, 1.0, eta); });
      };
      const auto pairs = pairsFor(*bsdf, false);
      for (TransportMode m : {TransportMode::Radiance, TransportMode::Importance})
        EXPECT_GT(compare(*bsdf, pairs, m, 1, label("roughplastic", c, "eta " + std::to_string(eta)), reference), 100);
    }
  printLargestError("roughplastic");
}

}  // namespace
