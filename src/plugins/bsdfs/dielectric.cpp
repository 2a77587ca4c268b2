// Smooth dielectric interface (glass, water): Fresnel-weighted mirror reflection and refraction,
// both delta lobes. Parameters as Mitsuba 0.6's `dielectric`.
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "core/plugin/plugin.h"
#include "core/bsdf/specular_factors.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class Dielectric final : public BSDF {
 public:
  explicit Dielectric(const Properties& props) {
    const float intIOR = lookupIOR(props, "intIOR", "bk7");
    const float extIOR = lookupIOR(props, "extIOR", "air");
    eta_ = intIOR / extIOR;
    const SpecularFactors factors = readSpecularFactors(props);
    reflectance_ = factors.reflectance;
    transmittance_ = factors.transmittance;
    const bool reflects = factors.reflects, transmits = factors.transmits;
    // An index-matched boundary (eta = 1) neither reflects nor bends light: a Null lobe.
    indexMatched_ = eta_ == 1.f;
    transmitLobe_ = indexMatched_ ? uint32_t(BSDFFlag::Null) : uint32_t(BSDFFlag::DeltaTransmission);
    flags_ = (reflects && !indexMatched_ ? uint32_t(BSDFFlag::DeltaReflection) : 0u) |
             (transmits ? transmitLobe_ : 0u) |
             (reflectance_->isConstant() && transmittance_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override {
    return glm::max(reflectance_->eval(si), transmittance_->eval(si));
  }
  std::string toString() const override {
    return "dielectric[eta=" + std::to_string(eta_) + ", specularReflectance=" + reflectance_->toString() +
           ", specularTransmittance=" + transmittance_->toString() + "]";
  }

 protected:
  // Both lobes are Dirac deltas: no density over solid angle.
  Spectrum evalLocal(const SurfaceInteraction&, const Vec3&, const Vec3&, TransportMode) const override {
    return Spectrum(0.f);
  }
  float pdfLocal(const SurfaceInteraction&, const Vec3&, const Vec3&, TransportMode) const override { return 0.f; }

  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2&, TransportMode mode,
                   BSDFSample& out) const override {
    float cosThetaT = 0.f;
    const float F = fresnelDielectric(Frame::cosTheta(wi), eta_, cosThetaT);
    const Spectrum reflectWeight = F * reflectance_->eval(si);
    const Spectrum transmitWeight = (1.f - F) * transmittance_->eval(si);
    // Choose a lobe in proportion to its (luminance-)weighted Fresnel term, so a dielectric whose
    // transmittance is zero only reflects and vice versa, and the estimator stays low-variance.
    const float pr = luminance(reflectWeight), pt = luminance(transmitWeight);
    if (!(pr + pt > 0.f)) return false;
    const float probReflect = pr / (pr + pt);
    out.pdf = 1.f;  // delta lobe (see BSDFSample::pdf)
    if (uLobe < probReflect) {
      out.wo = reflect(wi);
      out.weight = reflectWeight / probReflect;
      out.sampledLobe = BSDFFlag::DeltaReflection;
      out.eta = 1.f;
      return true;
    }
    out.wo = refract(wi, cosThetaT, eta_);
    // Relative IOR n(wo side) / n(wi side).
    const float etaRel = cosThetaT < 0.f ? eta_ : 1.f / eta_;
    // Radiance is compressed into a smaller solid angle on entering the denser medium: its
    // transport through the interface carries the factor (n_wi / n_wo)^2; importance does not
    // (Veach's thesis, sec. 5.2, eq. 5.11 and the adjoint BSDF of sec. 5.2.2).
    const float scale = mode == TransportMode::Radiance ? 1.f / (etaRel * etaRel) : 1.f;
    out.weight = transmitWeight * (scale / (1.f - probReflect));
    out.sampledLobe = transmitLobe_;
    out.eta = etaRel;
    return true;
  }

 private:
  float eta_ = 1.5f;  // interior / exterior
  bool indexMatched_ = false;
  uint32_t transmitLobe_ = BSDFFlag::DeltaTransmission;
  TexturePtr reflectance_, transmittance_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "dielectric", lp::Dielectric,
                 "Smooth dielectric boundary (glass, water): Fresnel-weighted specular reflection and refraction.\n"
                 "- intIOR (float or material name, \"bk7\"): interior index of refraction\n"
                 "- extIOR (float or material name, \"air\"): exterior index of refraction\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the reflected component\n"
                 "- specularTransmittance (spectrum or texture, 1): factor on the transmitted component\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance or transmittance above 1 below 1 (with a warning)")
