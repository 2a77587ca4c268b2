// Rough metal: microfacet reflection with the exact conductor Fresnel term, one-sided like
// Mitsuba 0.6's `roughconductor` (wrap it in `twosided` for both sides).
//
//   f(wi, wo) = R F(wi.h) D(h) G(wi, wo, h) / (4 cos(theta_i) cos(theta_o)),  h = (wi + wo)/|wi + wo|
// (Walter et al. 2007, eq. 20, with their half-vector h_r of eq. 13). The microfacet terms are in
// core/bsdf/microfacet.h. Sampling draws the microfacet normal (visible normals by default) and
// reflects wi about it; the density of wo is pdf(m) / (4 |wo.m|) (Walter et al. 2007, eq. 14).
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "core/bsdf/microfacet.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"
#include <sstream>

namespace lp {
namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

class RoughConductor final : public BSDF {
 public:
  explicit RoughConductor(const Properties& props) {
    microfacet_ = readMicrofacetSettings(props, /*allowAnisotropic=*/true);
    // Mitsuba 0.6: `material` names the conductor (default Cu); `eta` and `k` override its
    // values; everything is relative to the exterior IOR `extEta`.
    materialName_ = props.getString("material", "Cu");
    Spectrum eta, k;
    if (!lookupConductor(materialName_, eta, k))
      props.fail("material", "unknown conductor \"" + materialName_ + "\"; the known ones are " +
                                 joinNames(knownConductorNames()));
    eta = props.getColor("eta", eta);
    k = props.getColor("k", k);
    const float extEta = lookupIOR(props, "extEta", "air");
    if (!(extEta > 0.f)) props.fail("extEta", "\"extEta\" must be a positive index of refraction");
    eta_ = eta / extEta;
    k_ = k / extEta;
    specularReflectance_ =
        ensureEnergyConservation(props, "specularReflectance", getTexture(props, "specularReflectance", 1.f));
    const bool varying = !microfacet_.isConstant() || !specularReflectance_->isConstant();
    flags_ = BSDFFlag::GlossyReflection | BSDFFlag::FrontSideOnly | (varying ? uint32_t(BSDFFlag::SpatiallyVarying) : 0u);
  }

  Spectrum albedo(const SurfaceInteraction& si) const override {
    return specularReflectance_->eval(si) * fresnelConductor(1.f, eta_, k_);
  }

  std::string toString() const override {
    std::ostringstream os;
    os << "roughconductor[" << microfacet_.toString() << ", material=" << materialName_ << ", eta=(" << eta_.x
       << ", " << eta_.y << ", " << eta_.z << "), k=(" << k_.x << ", " << k_.y << ", " << k_.z
       << "), specularReflectance=" << specularReflectance_->toString() << "]";
    return os.str();
  }

 protected:
  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (wi.z <= 0.f || wo.z <= 0.f) return Spectrum(0.f);
    const Vec3 h = glm::normalize(wi + wo);
    const MicrofacetDistribution distr = microfacet_.at(si);
    const float D = distr.D(h);
    if (D == 0.f) return Spectrum(0.f);
    const float G = distr.G(wi, wo, h);
    const Spectrum F = fresnelConductor(glm::dot(wi, h), eta_, k_);
    return specularReflectance_->eval(si) * F * (D * G / (4.f * wi.z * wo.z));
  }

  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (wi.z <= 0.f || wo.z <= 0.f) return 0.f;
    const Vec3 h = glm::normalize(wi + wo);
    return microfacet_.at(si).pdf(wi, h) / (4.f * glm::dot(wo, h));
  }

  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float, const Point2& u, TransportMode mode,
                   BSDFSample& out) const override {
    if (wi.z <= 0.f) return false;
    const Vec3 m = microfacet_.at(si).sample(wi, u);
    const Vec3 wo = 2.f * glm::dot(wi, m) * m - wi;
    if (wo.z <= 0.f) return false;
    // The weight is computed from eval() and pdf() at the sampled direction so that it equals
    // f |cos| / pdf exactly as the other methods report them.
    out.pdf = pdfLocal(si, wi, wo, mode);
    if (!(out.pdf > 0.f)) return false;
    out.wo = wo;
    out.weight = evalLocal(si, wi, wo, mode) * (wo.z / out.pdf);
    out.sampledLobe = BSDFFlag::GlossyReflection;
    out.eta = 1.f;
    return true;
  }

 private:
  MicrofacetSettings microfacet_;
  std::string materialName_;
  Spectrum eta_{0.f}, k_{1.f};
  TexturePtr specularReflectance_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "roughconductor", lp::RoughConductor,
                 "Rough conductor (microfacet reflection off a metal), front side only.\n"
                 "- distribution (string, beckmann): beckmann | ggx | phong (alias as)\n"
                 "- alpha (float or texture, 0.1): roughness (Beckmann RMS slope); phong uses exponent 2/alpha^2 - 2\n"
                 "- alphaU, alphaV (float or texture, alpha): anisotropic roughness along the tangents; each defaults to alpha\n"
                 "- material (string, Cu): conductor name, or none for a perfect mirror\n"
                 "- eta, k (spectrum, from material): real and imaginary part of the conductor's IOR\n"
                 "- extEta (float or string, air): IOR of the surrounding dielectric\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the reflection\n"
                 "- sampleVisible (boolean, true): sample visible normals (not for phong)\n"
                 "- ensureEnergyConservation (boolean, true): scale a specularReflectance above 1 below 1 (with a warning)")
