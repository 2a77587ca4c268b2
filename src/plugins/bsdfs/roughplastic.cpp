// Rough plastic: a diffuse base under a rough dielectric coating, as Mitsuba 0.6's `roughplastic`
// defines it (one-sided; isotropic roughness only):
//
//   f = Rs F(wi.h) D G / (4 cos_i cos_o)                                  (Walter et al. 2007, eq. 20)
//     + (Rd' / pi) T(cos_i) T(cos_o) / eta^2,
//   Rd' = Rd / (1 - Fdr)          (nonlinear = false: the texture colour is the result's colour)
//   Rd' = Rd / (1 - Rd Fdr)       (nonlinear = true: repeated internal bounces saturate colours)
//
// T is the rough transmittance of the coating for light arriving from outside (the share of
// energy the microfacet interface transmits, core/bsdf/rough_transmittance.h) and Fdr = 1 minus
// the cosine-weighted mean transmittance from inside (eta inverted), i.e. the rough analogue of
// the internal diffuse Fresnel reflectance. The base is Lambertian, light refracts into and out of
// the coating (compressing radiance by 1/eta^2 on the way out, Veach's thesis eq. 5.8), and the
// geometric series of internal reflections gives the 1 / (1 - Rd Fdr) factor; Mitsuba's linear
// mode keeps the texture colour by dividing by (1 - Fdr) instead. Mitsuba reads T and Fdr from
// precomputed tables; here both are computed by quadrature when the material is built.
//
// Sampling (as Mitsuba): the specular lobe is chosen with probability
//   p = (1 - T(cos_i)) w / ((1 - T(cos_i)) w + T(cos_i) (1 - w)),  w = lum(mean Rs) / (lum(mean Rs) + lum(mean Rd)),
// else the cosine-weighted diffuse lobe; pdf() is the mixture of both densities.
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "core/bsdf/microfacet.h"
#include "core/bsdf/rough_transmittance.h"
#include "core/math/warp.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"
#include <memory>
#include <sstream>

namespace lp {
namespace {

class RoughPlastic final : public BSDF {
 public:
  explicit RoughPlastic(const Properties& props) {
    microfacet_ = readMicrofacetSettings(props, /*allowAnisotropic=*/false);
    const float intIOR = lookupIOR(props, "intIOR", "polypropylene");
    const float extIOR = lookupIOR(props, "extIOR", "air");
    if (!(intIOR > 0.f) || !(extIOR > 0.f))
      props.fail(intIOR > 0.f ? "extIOR" : "intIOR", "indices of refraction must be positive");
    if (intIOR == extIOR)
      props.fail(props.has("intIOR") ? "intIOR" : "extIOR", "intIOR and extIOR must differ");
    eta_ = intIOR / extIOR;
    nonlinear_ = props.getBool("nonlinear", false);
    // Each reflectance is kept below 1 on its own, as Mitsuba 0.6 does (core/bsdf/energy.h).
    specularReflectance_ =
        ensureEnergyConservation(props, "specularReflectance", getTexture(props, "specularReflectance", 1.f));
    diffuseReflectance_ =
        ensureEnergyConservation(props, "diffuseReflectance", getTexture(props, "diffuseReflectance", 0.5f));

    const float sAvg = luminance(specularReflectance_->mean());
    const float dAvg = luminance(diffuseReflectance_->mean());
    specularSamplingWeight_ = sAvg + dAvg > 0.f ? sAvg / (sAvg + dAvg) : 0.5f;

    // Roughness range for the transmittance tables: one node for a constant alpha.
    const TexturePtr& alpha = microfacet_.alphaU;
    const float alphaMax = alpha->maximum();
    const float alphaMin = alpha->isConstant() ? alphaMax : 0.f;
    external_ = std::make_shared<RoughTransmittanceTable>(microfacet_.type, eta_, alphaMin, alphaMax);
    internal_ = std::make_shared<RoughTransmittanceTable>(microfacet_.type, 1.f / eta_, alphaMin, alphaMax,
                                                          /*withCurve=*/false);

    const bool varying = !microfacet_.isConstant() || !specularReflectance_->isConstant() ||
                         !diffuseReflectance_->isConstant();
    flags_ = BSDFFlag::GlossyReflection | BSDFFlag::DiffuseReflection | BSDFFlag::FrontSideOnly |
             (varying ? uint32_t(BSDFFlag::SpatiallyVarying) : 0u);
  }

  Spectrum albedo(const SurfaceInteraction& si) const override {
    const float alpha = microfacet_.at(si).alphaU();
    return diffuseReflectance_->eval(si) * external_->evalDiffuse(alpha);
  }

  std::string toString() const override {
    std::ostringstream os;
    os << "roughplastic[" << microfacet_.toString() << ", eta=" << eta_
       << ", specularReflectance=" << specularReflectance_->toString()
       << ", diffuseReflectance=" << diffuseReflectance_->toString()
       << ", nonlinear=" << (nonlinear_ ? "true" : "false")
       << ", specularSamplingWeight=" << specularSamplingWeight_ << "]";
    return os.str();
  }

 protected:
  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (wi.z <= 0.f || wo.z <= 0.f) return Spectrum(0.f);
    const MicrofacetDistribution distr = microfacet_.at(si);
    const float alpha = distr.alphaU();
    Spectrum result(0.f);

    const Vec3 h = glm::normalize(wi + wo);
    const float D = distr.D(h);
    if (D > 0.f) {
      const float F = fresnelDielectric(glm::dot(wi, h), eta_);
      const float G = distr.G(wi, wo, h);
      result += specularReflectance_->eval(si) * (F * D * G / (4.f * wi.z * wo.z));
    }

    Spectrum diffuse = diffuseReflectance_->eval(si);
    const float Fdr = 1.f - internal_->evalDiffuse(alpha);
    if (nonlinear_) diffuse /= Spectrum(1.f) - diffuse * Fdr;
    else diffuse /= 1.f - Fdr;
    const float T12 = external_->eval(wi.z, alpha), T21 = external_->eval(wo.z, alpha);
    result += diffuse * (InvPi * T12 * T21 / (eta_ * eta_));
    return result;
  }

  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (wi.z <= 0.f || wo.z <= 0.f) return 0.f;
    const MicrofacetDistribution distr = microfacet_.at(si);
    const float pSpecular = specularProbability(wi.z, distr.alphaU());
    const Vec3 h = glm::normalize(wi + wo);
    const float specular = distr.pdf(wi, h) / (4.f * glm::dot(wo, h));
    return pSpecular * specular + (1.f - pSpecular) * warp::squareToCosineHemispherePdf(wo);
  }

  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode mode,
                   BSDFSample& out) const override {
    if (wi.z <= 0.f) return false;
    const MicrofacetDistribution distr = microfacet_.at(si);
    Vec3 wo;
    if (uLobe < specularProbability(wi.z, distr.alphaU())) {
      const Vec3 m = distr.sample(wi, u);
      wo = 2.f * glm::dot(wi, m) * m - wi;
      if (wo.z <= 0.f) return false;
      out.sampledLobe = BSDFFlag::GlossyReflection;
    } else {
      wo = warp::squareToCosineHemisphere(u);
      out.sampledLobe = BSDFFlag::DiffuseReflection;
    }
    // The weight uses the full mixture density, as pdf() reports it.
    out.pdf = pdfLocal(si, wi, wo, mode);
    if (!(out.pdf > 0.f)) return false;
    out.wo = wo;
    out.weight = evalLocal(si, wi, wo, mode) * (wo.z / out.pdf);
    out.eta = 1.f;
    return true;
  }

 private:
  float specularProbability(float cosThetaI, float alpha) const {
    const float pSpec = (1.f - external_->eval(cosThetaI, alpha)) * specularSamplingWeight_;
    const float pDiff = external_->eval(cosThetaI, alpha) * (1.f - specularSamplingWeight_);
    return pSpec + pDiff > 0.f ? pSpec / (pSpec + pDiff) : 1.f;
  }

  MicrofacetSettings microfacet_;
  float eta_ = 1.49f;  // intIOR / extIOR
  bool nonlinear_ = false;
  TexturePtr specularReflectance_, diffuseReflectance_;
  float specularSamplingWeight_ = 0.5f;
  std::shared_ptr<const RoughTransmittanceTable> external_, internal_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "roughplastic", lp::RoughPlastic,
                 "Rough plastic: diffuse base under a rough dielectric coating, front side only.\n"
                 "- distribution (string, beckmann): beckmann | ggx | phong (alias as); isotropic only\n"
                 "- alpha (float or texture, 0.1): roughness (Beckmann RMS slope); phong uses exponent 2/alpha^2 - 2\n"
                 "- intIOR (float or string, polypropylene): interior index of refraction\n"
                 "- extIOR (float or string, air): exterior index of refraction\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the specular reflection\n"
                 "- diffuseReflectance (spectrum or texture, 0.5): albedo of the diffuse base\n"
                 "- nonlinear (boolean, false): account for colour shifts from internal scattering\n"
                 "- sampleVisible (boolean, true): sample visible normals (not for phong)\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance above 1 below 1 (with a warning)")
