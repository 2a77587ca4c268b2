// Rough dielectric interface (ground glass): microfacet reflection and refraction after Walter,
// Marschner, Li and Torrance, "Microfacet Models for Refraction through Rough Surfaces", EGSR 2007
// (cited [W07]), as Mitsuba 0.6's `roughdielectric`. Two-sided: wi may lie on either side.
//
// Notation: eta = IOR on the far side of the interface / IOR on wi's side (intIOR/extIOR when wi
// is outside, the inverse when inside); h = the microfacet normal, oriented to +z.
//   reflection   (wi, wo same side): h = normalize(wi + wo)            [W07 eq. 13]
//                f = Rs F(wi.h) D G / (4 |cos_i| |cos_o|)               [W07 eq. 20]
//   transmission (opposite sides):   h = normalize(wi + eta wo)         [W07 eq. 16]
//                f = Ts (1 - F) D G |wi.h| |wo.h| / (|cos_i| |cos_o| (wi.h + eta wo.h)^2) * s(mode)
// Transport-mode factor s (Veach's thesis, sec. 5.2): [W07 eq. 21] is the BTDF for light that
// arrives along its i and leaves along o, with the factor eta_o^2 / (eta_i i.h + eta_o o.h)^2.
// In importance mode our wi is that light direction (i = wi, o = wo), which gives
//   eta_wo^2 / (eta_wi wi.h + eta_wo wo.h)^2 = eta^2 / (wi.h + eta wo.h)^2,   so s = eta^2.
// In radiance mode wi is the camera side (i = wo, o = wi); [W07 eq. 21] then gives
//   eta_wi^2 / (eta_wo wo.h + eta_wi wi.h)^2 = 1 / (wi.h + eta wo.h)^2,       so s = 1,
// i.e. the radiance-mode BTDF is the importance-mode one divided by eta^2: radiance is compressed
// by (eta_t / eta_i)^2 when it crosses into a denser medium (Veach eq. 5.8), importance is not.
//
// Sampling [W07 sec. 5.3]: draw m (visible normals from wi by default), choose reflection with
// probability F(wi.m), else refraction; the density of wo is pdf(m) times the Jacobian
// 1 / (4 |wo.h|) [W07 eq. 14] or eta^2 |wo.h| / (wi.h + eta wo.h)^2 [W07 eq. 17]. Without visible
// normals, m is drawn from D cos with the roughness widened by (1.2 - 0.2 sqrt|cos_i|) [W07 sec.
// 5.3], which tames the weights at grazing angles; pdf() uses the same widened distribution.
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

class RoughDielectric final : public BSDF {
 public:
  explicit RoughDielectric(const Properties& props) {
    microfacet_ = readMicrofacetSettings(props, /*allowAnisotropic=*/true);
    const float intIOR = lookupIOR(props, "intIOR", "bk7");
    const float extIOR = lookupIOR(props, "extIOR", "air");
    if (!(intIOR > 0.f) || !(extIOR > 0.f))
      props.fail(intIOR > 0.f ? "extIOR" : "intIOR", "indices of refraction must be positive");
    if (intIOR == extIOR)
      props.fail(props.has("intIOR") ? "intIOR" : "extIOR",
                 "intIOR equals extIOR: the interface would be invisible (use a null or mask BSDF instead)");
    eta_ = intIOR / extIOR;
    // Each factor is kept below 1 on its own, as Mitsuba 0.6 does (core/bsdf/energy.h).
    specularReflectance_ =
        ensureEnergyConservation(props, "specularReflectance", getTexture(props, "specularReflectance", 1.f));
    specularTransmittance_ =
        ensureEnergyConservation(props, "specularTransmittance", getTexture(props, "specularTransmittance", 1.f));
    const bool varying = !microfacet_.isConstant() || !specularReflectance_->isConstant() ||
                         !specularTransmittance_->isConstant();
    flags_ = BSDFFlag::GlossyReflection | BSDFFlag::GlossyTransmission |
             (varying ? uint32_t(BSDFFlag::SpatiallyVarying) : 0u);
  }

  Spectrum albedo(const SurfaceInteraction& si) const override {
    const float F = fresnelDielectric(1.f, eta_);
    return specularReflectance_->eval(si) * F + specularTransmittance_->eval(si) * (1.f - F);
  }

  std::string toString() const override {
    std::ostringstream os;
    os << "roughdielectric[" << microfacet_.toString() << ", eta=" << eta_
       << ", specularReflectance=" << specularReflectance_->toString()
       << ", specularTransmittance=" << specularTransmittance_->toString() << "]";
    return os.str();
  }

 protected:
  // The microfacet normal of a pair of directions, or false when there is none. Written in terms
  // of the direction on the exterior (+z) side, so that swapping wi and wo gives bit-identical
  // results (the adjoint and reciprocity relations then hold exactly, even near the critical
  // angle where F changes quickly). `cosFresnel` is the exterior-side cosine for F.
  bool halfVector(const Vec3& wi, const Vec3& wo, Vec3& h, float& etaFar, float& cosFresnel) const {
    const bool reflection = wi.z * wo.z > 0.f;
    etaFar = wi.z > 0.f ? eta_ : 1.f / eta_;
    const Vec3& top = wi.z > 0.f ? wi : wo;
    const Vec3& bottom = wi.z > 0.f ? wo : wi;
    h = reflection ? wi + wo : top + eta_ * bottom;  // [W07 eq. 16] with the absolute IORs
    const float len = glm::length(h);
    if (!(len > 0.f)) return false;
    h /= len;
    if (h.z < 0.f) h = -h;
    cosFresnel = reflection ? 0.5f * (glm::dot(wi, h) + glm::dot(wo, h)) : glm::dot(top, h);
    return h.z > 0.f;
  }

  // The distribution sample() draws normals from (see the header comment).
  MicrofacetDistribution samplingDistribution(const MicrofacetDistribution& distr, const Vec3& wi) const {
    if (distr.samplesVisible()) return distr;
    return distr.scaled(1.2f - 0.2f * std::sqrt(std::abs(wi.z)));
  }

  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const override {
    if (wi.z == 0.f || wo.z == 0.f) return Spectrum(0.f);
    Vec3 h;
    float eta, cosF;
    if (!halfVector(wi, wo, h, eta, cosF)) return Spectrum(0.f);
    const MicrofacetDistribution distr = microfacet_.at(si);
    const float D = distr.D(h);
    if (D == 0.f) return Spectrum(0.f);
    const float G = distr.G(wi, wo, h);  // zero unless both sides see their side of the facet
    if (G == 0.f) return Spectrum(0.f);
    const float hi = glm::dot(wi, h), ho = glm::dot(wo, h);
    const float F = fresnelDielectric(cosF, eta_);
    const float cosProduct = std::abs(wi.z * wo.z);
    if (wi.z * wo.z > 0.f)
      return specularReflectance_->eval(si) * (F * D * G / (4.f * cosProduct));
    const float denom = hi + eta * ho;
    const float modeFactor = mode == TransportMode::Importance ? eta * eta : 1.f;
    const float value = (1.f - F) * D * G * std::abs(hi * ho) / (cosProduct * denom * denom) * modeFactor;
    return specularTransmittance_->eval(si) * value;
  }

  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (wi.z == 0.f || wo.z == 0.f) return 0.f;
    Vec3 h;
    float eta, cosF;
    if (!halfVector(wi, wo, h, eta, cosF)) return 0.f;
    const float hi = glm::dot(wi, h), ho = glm::dot(wo, h);
    // sample() only produces directions on the facet's proper sides (see the G1 checks).
    if (hi * wi.z <= 0.f || ho * wo.z <= 0.f) return 0.f;
    const MicrofacetDistribution distr = samplingDistribution(microfacet_.at(si), wi);
    const float pm = distr.pdf(wi, h);
    const float F = fresnelDielectric(cosF, eta_);
    if (wi.z * wo.z > 0.f) return pm * F / (4.f * std::abs(ho));
    const float denom = hi + eta * ho;
    return pm * (1.f - F) * eta * eta * std::abs(ho) / (denom * denom);
  }

  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode mode,
                   BSDFSample& out) const override {
    if (wi.z == 0.f) return false;
    const MicrofacetDistribution distr = samplingDistribution(microfacet_.at(si), wi);
    const Vec3 m = distr.sample(wi, u);
    const float cosI = glm::dot(wi, m);
    if (cosI * wi.z <= 0.f) return false;  // the back of a facet (only without visible normals)
    float cosT;
    const float F = fresnelDielectric(cosI, eta_, cosT);
    Vec3 wo;
    if (uLobe < F) {
      wo = 2.f * cosI * m - wi;
      if (wo.z * wi.z <= 0.f) return false;
      out.sampledLobe = BSDFFlag::GlossyReflection;
      out.eta = 1.f;
    } else {
      // Refraction about m: tangential part scaled by 1/eta, normal part cosT (signed, fresnel.h).
      const float invEta = wi.z > 0.f ? 1.f / eta_ : eta_;
      wo = m * (cosI * invEta + cosT) - wi * invEta;
      if (wo.z * wi.z >= 0.f) return false;
      out.sampledLobe = BSDFFlag::GlossyTransmission;
      out.eta = wi.z > 0.f ? eta_ : 1.f / eta_;
    }
    // Weight from eval() and pdf() at the sampled direction, so the three methods agree exactly.
    out.pdf = pdfLocal(si, wi, wo, mode);
    if (!(out.pdf > 0.f)) return false;
    out.wo = wo;
    out.weight = evalLocal(si, wi, wo, mode) * (std::abs(wo.z) / out.pdf);
    return true;
  }

 private:
  MicrofacetSettings microfacet_;
  float eta_ = 1.5f;  // intIOR / extIOR
  TexturePtr specularReflectance_, specularTransmittance_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "roughdielectric", lp::RoughDielectric,
                 "Rough dielectric interface (microfacet reflection and refraction), both sides.\n"
                 "- distribution (string, beckmann): beckmann | ggx | phong (alias as)\n"
                 "- alpha (float or texture, 0.1): roughness (Beckmann RMS slope); phong uses exponent 2/alpha^2 - 2\n"
                 "- alphaU, alphaV (float or texture, alpha): anisotropic roughness along the tangents; each defaults to alpha\n"
                 "- intIOR (float or string, bk7): interior index of refraction\n"
                 "- extIOR (float or string, air): exterior index of refraction\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the reflection\n"
                 "- specularTransmittance (spectrum or texture, 1): factor on the transmission\n"
                 "- sampleVisible (boolean, true): sample visible normals (not for phong)\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance or transmittance above 1 below 1 (with a warning)")
