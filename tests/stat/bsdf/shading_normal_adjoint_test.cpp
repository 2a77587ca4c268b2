// The adjoint BSDF with shading normals, for every BSDF plugin, at a hit whose geometric normal
// is tilted against the shading normal (makeTiltedInteraction): the only configuration in which
// the importance-mode correction of BSDF::eval/sample (core/bsdf/bsdf.cpp) and bumpmap's
// importance-mode cosine ratio do anything.
//
// The identity, derived (Veach's thesis, sec. 5.3; the conventions of core/bsdf/bsdf.h):
// In radiance mode f_rad(a, b) is what the integrator multiplies by |b.ns| to carry light from b
// to the camera side a. The physical BSDF, defined with the geometric normal, is therefore
//   f_true(b -> a) = f_rad(a, b) |b.ns| / |b.ng|.
// In importance mode the integrator multiplies f_imp(wi, wo) by |wo.ns| to carry power from the
// light side wi to wo, while the adjoint transport equation carries it with f_true(wi -> wo)
// |wo.ng| (Veach eq. 5.19 and the adjoint of sec. 3.7). So
//   f_imp(wi, wo) |wo.ns| = f_true(wi -> wo) |wo.ng| = f_rad(wo, wi) |wi.ns| |wo.ng| / |wi.ng|,
//   f_imp(wi, wo) = f_rad(wo, wi) * |wi.ns| |wo.ng| / (|wi.ng| |wo.ns|),
// which is the factor bsdf.h documents. Below it is computed from the world-space vectors, not
// through BSDF::shadingNormalCorrection.
//
// For a delta lobe with interface normal nd (the shading normal, or bumpmap's tilted normal) the
// same identity holds between the delta distributions. With f_rad(a, b) = W_rad(a) delta(b - T(a))
// / |b.ns| and the change of variables of the specular map, delta(wi - T(wo)) = delta(wo - T(wi))
// dw_o / dw_i, where eta_o^2 |wo.nd| dw_o = eta_i^2 |wi.nd| dw_i (Veach sec. 5.2: projected solid
// angle times eta^2 is preserved by refraction), the sample weights obey
//   W_imp(wi -> wo) = W_rad(wo -> wi) * (|wo.ng| / |wi.ng|) * (|wi.nd| eta_wi^2) / (|wo.nd| eta_wo^2).
// For mirror reflection and straight pass-through the last factor is 1.
//
// Broken variants this file rejects (each run once by hand):
//  - BSDF::eval and BSDF::sample without the correction: the adjoint checks failed for every
//    plugin with a smooth lobe ("diffuse: 1735 of 4448 pairs differ, first: f_imp 0.159155 but
//    f_rad(wo, wi) * correction 0.337966"; the other pairs have f = 0 on both sides) and for every
//    delta lobe ("conductor: 3893 of 3893 delta pairs differ, first: lobe 16: W_imp 0.92259 but
//    W_rad(wo -> wi) * ratio 1.21801"); the weight checks passed (eval and sample still agreed).
//  - BSDF::sample without the correction, BSDF::eval with it: the weight check failed ("diffuse
//    cos_i 0.9: ... weight 0.5 but eval*|cos|/pdf 1.08553") and the delta checks as above.
//  - bumpmap's cosine ratio (and its sample-weight factor) taken about wo in importance mode as
//    in radiance mode: the three bumpmap cases failed ("bumpmap(roughdielectric): 2890 of 4431
//    pairs differ"), while the existing BumpMap and Mask tests all passed with it.
#include "bsdf_helpers.h"
#include "core/texture/texture.h"
#include <functional>
#include <iostream>
#include <set>
#include <sstream>

using namespace lp;
using namespace lptest;

namespace {

// Height = a u + b v. With dp/du = s and dp/dv = t the bumped normal is (-a, -b, 1) / |.| in the
// shading frame (Blinn 1978; bumpmap.cpp).
class PlaneHeight final : public Texture {
 public:
  PlaneHeight(float a, float b) : a_(a), b_(b) {}
  Spectrum eval(const SurfaceInteraction& si) const override { return Spectrum(a_ * si.uv.x + b_ * si.uv.y); }
  Spectrum mean() const override { return Spectrum(0.5f * (a_ + b_)); }
  float maximum() const override { return a_ + b_; }
  std::string toString() const override { return "plane height"; }

 private:
  float a_, b_;
};

constexpr float kBumpA = 0.35f, kBumpB = -0.2f;

struct Case {
  std::string label, plugin;  // plugin: the outermost plugin's name (for the coverage check)
  std::shared_ptr<const BSDF> bsdf;
  bool refracts = false;      // eta_inside = 1.5 below the interface, 1 above
  Vec3 interfaceNormal{0, 0, 1};  // nd in the shading frame: which side of the interface is inside
};

ObjectPtr child(const std::string& name, const Properties& p = Properties()) {
  return std::const_pointer_cast<BSDF>(makeBSDF(name, p));
}

Properties glass(const std::string& distribution = "", float alpha = 0.f) {
  Properties p;
  p.setFloat("intIOR", 1.5f);
  p.setFloat("extIOR", 1.f);
  if (!distribution.empty()) {
    p.setString("distribution", distribution);
    p.setFloat("alpha", alpha);
  }
  return p;
}

std::shared_ptr<const BSDF> bumped(ObjectPtr nested) {
  Properties p;
  p.addChild(std::make_shared<PlaneHeight>(kBumpA, kBumpB));
  p.addChild(nested);
  return makeBSDF("bumpmap", p);
}

std::vector<Case> cases() {
  std::vector<Case> c;
  Properties rough;
  rough.setFloat("alpha", 0.5f);
  c.push_back({"diffuse", "diffuse", makeBSDF("diffuse")});
  c.push_back({"roughdiffuse", "roughdiffuse", makeBSDF("roughdiffuse", rough)});
  c.push_back({"plastic", "plastic", makeBSDF("plastic")});
  Properties rp;
  rp.setString("distribution", "ggx");
  rp.setFloat("alpha", 0.2f);
  c.push_back({"roughplastic", "roughplastic", makeBSDF("roughplastic", rp)});
  Properties gold;
  gold.setString("material", "Au");
  c.push_back({"conductor", "conductor", makeBSDF("conductor", gold)});
  Properties rc = gold;
  rc.setFloat("alphaU", 0.1f);
  rc.setFloat("alphaV", 0.4f);
  c.push_back({"roughconductor", "roughconductor", makeBSDF("roughconductor", rc)});
  c.push_back({"dielectric", "dielectric", makeBSDF("dielectric", glass()), true});
  c.push_back({"roughdielectric", "roughdielectric", makeBSDF("roughdielectric", glass("ggx", 0.3f)), true});
  c.push_back({"thindielectric", "thindielectric", makeBSDF("thindielectric", glass())});
  Properties mask;
  mask.setFloat("opacity", 0.6f);
  mask.addChild(child("roughconductor", rc));
  c.push_back({"mask(roughconductor)", "mask", makeBSDF("mask", mask)});
  Properties two;
  two.addChild(child("plastic"));
  c.push_back({"twosided(plastic)", "twosided", makeBSDF("twosided", two)});
  const Vec3 nBumped = glm::normalize(Vec3(-kBumpA, -kBumpB, 1.f));
  c.push_back({"bumpmap(roughdielectric)", "bumpmap", bumped(child("roughdielectric", glass("beckmann", 0.2f))), true,
               nBumped});
  c.push_back({"bumpmap(dielectric)", "bumpmap", bumped(child("dielectric", glass())), true, nBumped});
  c.push_back({"bumpmap(roughdiffuse)", "bumpmap", bumped(child("roughdiffuse", rough)), false, nBumped});
  return c;
}

// |wi.ns| |wo.ng| / (|wi.ng| |wo.ns|) from the world-space vectors of the hit.
double correction(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo) {
  const Vec3d ns(si.shading.n), ng(si.ng);
  const Vec3d a(si.toWorld(wi)), b(si.toWorld(wo));
  return std::abs(glm::dot(a, ns)) * std::abs(glm::dot(b, ng)) / (std::abs(glm::dot(a, ng)) * std::abs(glm::dot(b, ns)));
}

// |wo.ng| / |wi.ng|.
double geometricCosineRatio(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo) {
  const Vec3d ng(si.ng);
  return std::abs(glm::dot(Vec3d(si.toWorld(wo)), ng)) / std::abs(glm::dot(Vec3d(si.toWorld(wi)), ng));
}

// Directions away from the normals' horizons, where the factor above diverges.
bool wellInside(const SurfaceInteraction& si, const Vec3& w) {
  return std::abs(w.z) > 0.05f && std::abs(glm::dot(si.toWorld(w), si.ng)) > 0.1f;
}

// Relative agreement: float evaluation of the same product in another order (eval(wi, wo) against
// eval(wo, wi)) and the factor in float against double differ by a few ulps, 1e-6 relative; 1e-4
// is the tolerance the reciprocity tests use. The wrong variants are off by the factor itself,
// 10% and more at this tilt.
constexpr double kTolerance = 1e-4;
double relativeGap(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-6}); }
double largestGap = 0.0;  // over all comparisons of a test, printed for the record
bool agree(double a, double b) {
  const double gap = relativeGap(a, b);
  largestGap = std::max(largestGap, gap);
  return gap <= kTolerance;
}
void printLargestGap(const char* what) {
  std::cout << what << ": largest relative difference " << largestGap << "\n";
  largestGap = 0.0;
}

TEST(ShadingNormals, TheTiltedHitReallyTilts) {
  const SurfaceInteraction si = makeTiltedInteraction();
  EXPECT_NEAR(glm::dot(si.ng, si.shading.n), std::cos(25.f * Pi / 180.f), 1e-6f);
  EXPECT_GT(glm::length(si.shading.n - Vec3(0, 0, 1)), 0.1f) << "the shading frame is not the world frame";
  EXPECT_NEAR(glm::dot(si.dpdu, si.shading.n), 0.f, 1e-6f);
}

TEST(ShadingNormals, EveryBSDFPluginIsCovered) {
  std::set<std::string> covered;
  for (const Case& c : cases()) covered.insert(c.plugin);
  for (const std::string& name : PluginRegistry::instance().available(ObjectKind::BSDF))
    EXPECT_TRUE(covered.count(name)) << "no shading-normal adjoint case for the BSDF plugin \"" << name << "\"";
}

// f_imp(wi, wo) = f_rad(wo, wi) * correction, for pairs with wo uniform on the sphere and wo
// sampled from the BSDF (so narrow lobes are hit).
TEST(ShadingNormals, ImportanceEvalIsTheAdjointOfRadianceEval) {
  const SurfaceInteraction si = makeTiltedInteraction();
  for (const Case& c : cases()) {
    if (!c.bsdf->hasSmoothLobe()) continue;
    PCG32 rng(41, 5);
    int compared = 0, nonZero = 0, failures = 0;
    std::string first;
    for (int i = 0; i < 6000; ++i) {
      const Vec3 wi = warp::squareToUniformSphere(Point2(rng.nextFloat(), rng.nextFloat()));
      Vec3 wo = warp::squareToUniformSphere(Point2(rng.nextFloat(), rng.nextFloat()));
      BSDFSample s;
      const float uLobe = rng.nextFloat();
      const Point2 u(rng.nextFloat(), rng.nextFloat());
      if (i % 2 && c.bsdf->sample(si, wi, uLobe, u, TransportMode::Radiance, s) && !s.isDelta()) wo = s.wo;
      if (!wellInside(si, wi) || !wellInside(si, wo)) continue;
      const Spectrum imp = c.bsdf->eval(si, wi, wo, TransportMode::Importance);
      const Spectrum rad = c.bsdf->eval(si, wo, wi, TransportMode::Radiance);
      const double factor = correction(si, wi, wo);
      ++compared;
      nonZero += maxComponent(imp) > 0.f;
      for (int ch = 0; ch < 3; ++ch)
        if (!agree(imp[ch], rad[ch] * factor)) {
          if (failures++ == 0) {
            std::ostringstream os;
            os << "f_imp " << imp[ch] << " but f_rad(wo, wi) * correction " << rad[ch] * factor << " (correction "
               << factor << ", wi " << wi.x << " " << wi.y << " " << wi.z << ", wo " << wo.x << " " << wo.y << " "
               << wo.z << ")";
            first = os.str();
          }
          break;
        }
    }
    EXPECT_EQ(failures, 0) << c.label << ": " << failures << " of " << compared << " pairs differ, first: " << first;
    EXPECT_GT(nonZero, 1000) << c.label << ": the check must not be vacuous";
  }
  printLargestGap("smooth adjoint");
}

// W_imp(wi -> wo) against W_rad(wo -> wi) for delta samples (the identity in the header). The
// reverse sample uses the same uLobe: every lobe choice here depends on the Fresnel term or the
// cosine, which are the same at both ends of a mirror or refraction pair.
TEST(ShadingNormals, DeltaWeightsAreAdjoint) {
  const SurfaceInteraction si = makeTiltedInteraction();
  for (const Case& c : cases()) {
    if (!(c.bsdf->flags() & BSDFFlag::Delta)) continue;
    auto eta = [&](const Vec3& w) { return c.refracts && glm::dot(w, c.interfaceNormal) < 0.f ? 1.5 : 1.0; };
    PCG32 rng(43, 7);
    int compared = 0, failures = 0;
    std::set<uint32_t> lobes;
    std::string first;
    for (int i = 0; i < 10000; ++i) {
      const Vec3 wi = warp::squareToUniformSphere(Point2(rng.nextFloat(), rng.nextFloat()));
      const float uLobe = rng.nextFloat();
      const Point2 u(rng.nextFloat(), rng.nextFloat());
      BSDFSample fwd, back;
      if (!c.bsdf->sample(si, wi, uLobe, u, TransportMode::Importance, fwd) || !fwd.isDelta()) continue;
      if (!wellInside(si, wi) || !wellInside(si, fwd.wo)) continue;
      if (std::abs(glm::dot(wi, c.interfaceNormal)) < 0.05f) continue;
      const bool reversed = c.bsdf->sample(si, fwd.wo, uLobe, u, TransportMode::Radiance, back) &&
                            back.sampledLobe == fwd.sampledLobe && glm::length(back.wo - wi) < 1e-4f;
      EXPECT_TRUE(reversed) << c.label << ": the reverse sample (same uLobe) takes the same lobe back to wi";
      if (!reversed) continue;
      const Vec3& wo = fwd.wo;
      // The interface normal of the pair itself (bumpmap's tilted normal comes from float finite
      // differences): the half vector for a mirror, h ~ eta_wi wi + eta_wo wo for refraction
      // (Walter et al. 2007, eq. 16), for which the ratio |wi.nd| / |wo.nd| is 1 and |wi.h| / |wo.h|.
      double projected = 1.0;
      if ((fwd.sampledLobe & BSDFFlag::DeltaTransmission) && c.refracts) {
        const Vec3d h = glm::normalize(eta(wi) * Vec3d(wi) + eta(wo) * Vec3d(wo));
        projected = std::abs(glm::dot(Vec3d(wi), h)) / std::abs(glm::dot(Vec3d(wo), h));
      }
      const double ratio = geometricCosineRatio(si, wi, wo) * projected * (eta(wi) * eta(wi)) / (eta(wo) * eta(wo));
      ++compared;
      lobes.insert(fwd.sampledLobe);
      for (int ch = 0; ch < 3; ++ch)
        if (!agree(fwd.weight[ch], back.weight[ch] * ratio)) {
          if (failures++ == 0) {
            std::ostringstream os;
            os << "lobe " << fwd.sampledLobe << ": W_imp " << fwd.weight[ch] << " but W_rad(wo -> wi) * ratio "
               << back.weight[ch] * ratio;
            first = os.str();
          }
          break;
        }
    }
    EXPECT_EQ(failures, 0) << c.label << ": " << failures << " of " << compared << " delta pairs differ, first: " << first;
    EXPECT_GT(compared, 500) << c.label;
    EXPECT_EQ(lobes.size(), size_t(__builtin_popcount(c.bsdf->flags() & BSDFFlag::Delta))) << c.label << ": every delta lobe";
  }
  printLargestGap("delta adjoint");
}

// sample()'s importance-mode weight is eval * |cos wo| / pdf with the corrected eval, at the
// tilted hit, from both sides.
TEST(ShadingNormals, ImportanceSampleWeightsMatchEval) {
  const SurfaceInteraction si = makeTiltedInteraction();
  for (const Case& c : cases())
    for (float cosI : {0.9f, 0.4f, 0.15f, -0.3f, -0.8f}) {
      const Vec3 wi = directionFromCos(cosI, 1.3f);
      if (!wellInside(si, wi)) continue;
      const WeightCheckResult w = checkSampleWeights(*c.bsdf, si, wi, TransportMode::Importance, 5000);
      EXPECT_EQ(w.failures, 0) << c.label << " cos_i " << cosI << ": " << w.firstFailure;
    }
}

}  // namespace
