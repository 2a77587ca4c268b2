// Smooth plastic: a diffuse base under a smooth dielectric coating, with the light that the
// coating reflects back inside summed in closed form. Parameters as Mitsuba 0.6's `plastic`.
//
// Model (a Lambertian base under a smooth Fresnel interface, derived from the Fresnel terms):
//   specular: mirror reflection with weight F(cos theta_i) * specularReflectance;
//   diffuse:  f = (1 - F_i) (1 - F_o) / eta^2 * rho_eff / pi, where light enters through the
//             coating, scatters off the base and leaves again; the /eta^2 accounts for radiance
//             spreading from the denser medium into the exterior (Veach's thesis, sec. 5.2).
//   rho_eff:  light reflected by the base reaches the coating from inside with a diffuse
//             distribution, of which the fraction Fdr_int (fresnelDiffuseReflectance(1/eta)) is
//             reflected back down; the series rho sum (rho Fdr_int)^k = rho / (1 - rho Fdr_int)
//             ("nonlinear": saturates colours as real plastic does). By default Mitsuba keeps the
//             albedo linear in rho instead: rho / (1 - Fdr_int).
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "core/math/warp.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class Plastic final : public BSDF {
 public:
  explicit Plastic(const Properties& props) {
    const float intIOR = lookupIOR(props, "intIOR", "polypropylene");
    const float extIOR = lookupIOR(props, "extIOR", "air");
    eta_ = intIOR / extIOR;
    // Each reflectance is kept below 1 on its own, as Mitsuba 0.6 does (core/bsdf/energy.h).
    specular_ =
        ensureEnergyConservation(props, "specularReflectance", getTexture(props, "specularReflectance", 1.f));
    diffuse_ = ensureEnergyConservation(props, "diffuseReflectance", getTexture(props, "diffuseReflectance", 0.5f));
    nonlinear_ = props.getBool("nonlinear", false);
    fdrInt_ = fresnelDiffuseReflectance(1.f / eta_);
    // Lobe choice by the textures' mean luminance, then weighted by the Fresnel term per hit.
    const float s = luminance(specular_->mean()), d = luminance(diffuse_->mean());
    specularSamplingWeight_ = s + d > 0.f ? s / (s + d) : 0.f;
    flags_ = BSDFFlag::DeltaReflection | BSDFFlag::DiffuseReflection | BSDFFlag::FrontSideOnly |
             (specular_->isConstant() && diffuse_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return diffuse_->eval(si) + specular_->eval(si) * 0.04f; }
  std::string toString() const override {
    return "plastic[eta=" + std::to_string(eta_) + ", specularReflectance=" + specular_->toString() +
           ", diffuseReflectance=" + diffuse_->toString() + ", nonlinear=" + (nonlinear_ ? "true" : "false") + "]";
  }

 protected:
  Spectrum effectiveDiffuse(const SurfaceInteraction& si) const {
    const Spectrum rho = diffuse_->eval(si);
    return nonlinear_ ? rho / (Spectrum(1.f) - rho * fdrInt_) : rho / (1.f - fdrInt_);
  }
  // The diffuse lobe only (the specular one is a delta): f without the cosine.
  Spectrum diffuseLobe(const SurfaceInteraction& si, float cosI, float cosO) const {
    const float Fi = fresnelDielectric(cosI, eta_), Fo = fresnelDielectric(cosO, eta_);
    return effectiveDiffuse(si) * ((1.f - Fi) * (1.f - Fo) / (eta_ * eta_) * InvPi);
  }
  // Probability of picking the specular lobe at this incident angle.
  float probSpecular(float cosI) const {
    const float Fi = fresnelDielectric(cosI, eta_);
    const float s = Fi * specularSamplingWeight_, d = (1.f - Fi) * (1.f - specularSamplingWeight_);
    return s + d > 0.f ? s / (s + d) : 0.f;
  }

  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (Frame::cosTheta(wi) <= 0.f || Frame::cosTheta(wo) <= 0.f) return Spectrum(0.f);
    return diffuseLobe(si, Frame::cosTheta(wi), Frame::cosTheta(wo));
  }
  float pdfLocal(const SurfaceInteraction&, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (Frame::cosTheta(wi) <= 0.f || Frame::cosTheta(wo) <= 0.f) return 0.f;
    return (1.f - probSpecular(Frame::cosTheta(wi))) * warp::squareToCosineHemispherePdf(wo);
  }
  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode,
                   BSDFSample& out) const override {
    const float cosI = Frame::cosTheta(wi);
    if (cosI <= 0.f) return false;
    const float pSpec = probSpecular(cosI);
    out.eta = 1.f;
    if (uLobe < pSpec) {
      out.wo = reflect(wi);
      out.pdf = 1.f;  // delta lobe (see BSDFSample::pdf)
      out.weight = specular_->eval(si) * (fresnelDielectric(cosI, eta_) / pSpec);
      out.sampledLobe = BSDFFlag::DeltaReflection;
      return true;
    }
    out.wo = warp::squareToCosineHemisphere(u);
    const float cosO = Frame::cosTheta(out.wo);
    out.pdf = (1.f - pSpec) * warp::squareToCosineHemispherePdf(out.wo);
    if (!(out.pdf > 0.f)) return false;
    out.weight = diffuseLobe(si, cosI, cosO) * (cosO / out.pdf);
    out.sampledLobe = BSDFFlag::DiffuseReflection;
    return true;
  }

 private:
  float eta_ = 1.49f, fdrInt_ = 0.f, specularSamplingWeight_ = 0.5f;
  bool nonlinear_ = false;
  TexturePtr specular_, diffuse_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "plastic", lp::Plastic,
                 "Smooth plastic: specular dielectric coating over a diffuse base, with internal scattering.\n"
                 "- intIOR (float or material name, \"polypropylene\"): interior index of refraction\n"
                 "- extIOR (float or material name, \"air\"): exterior index of refraction\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the specular component\n"
                 "- diffuseReflectance (spectrum or texture, 0.5): albedo of the diffuse base\n"
                 "- nonlinear (boolean, false): account for the colour shift of internal scattering,\n"
                 "  rho / (1 - rho Fdr); when false the albedo stays linear, rho / (1 - Fdr)\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance above 1 below 1 (with a warning)")
