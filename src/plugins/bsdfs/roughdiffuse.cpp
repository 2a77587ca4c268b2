// Rough diffuse reflection (Oren-Nayar): Lambertian V-cavity microfacets with a Gaussian slope
// distribution, for clay, plaster or the moon's back-scattering look. One-sided, like Mitsuba
// 0.6's `roughdiffuse`. M. Oren and S. K. Nayar, "Generalization of Lambert's Reflectance
// Model", SIGGRAPH 1994.
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/math/warp.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class RoughDiffuse final : public BSDF {
 public:
  explicit RoughDiffuse(const Properties& props) {
    const std::string key = props.has("reflectance") ? "reflectance" : "diffuseReflectance";
    reflectance_ = ensureEnergyConservation(props, key, getTexture(props, key, 0.5f));
    alpha_ = getTexture(props, "alpha", 0.2f);
    useFastApprox_ = props.getBool("useFastApprox", false);
    if (alpha_->isConstant() && alpha_->mean().x < 0.f) props.fail("alpha", "\"alpha\" (roughness) must not be negative");
    flags_ = BSDFFlag::DiffuseReflection | BSDFFlag::FrontSideOnly |
             (reflectance_->isConstant() && alpha_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return reflectance_->eval(si); }
  std::string toString() const override {
    return std::string("roughdiffuse[reflectance=") + reflectance_->toString() + ", alpha=" + alpha_->toString() +
           ", useFastApprox=" + (useFastApprox_ ? "true" : "false") + "]";
  }

 protected:
  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (Frame::cosTheta(wi) <= 0.f || Frame::cosTheta(wo) <= 0.f) return Spectrum(0.f);
    return orenNayar(si, wi, wo);
  }
  float pdfLocal(const SurfaceInteraction&, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (Frame::cosTheta(wi) <= 0.f) return 0.f;
    return warp::squareToCosineHemispherePdf(wo);
  }
  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float, const Point2& u, TransportMode,
                   BSDFSample& out) const override {
    if (Frame::cosTheta(wi) <= 0.f) return false;
    out.wo = warp::squareToCosineHemisphere(u);
    out.pdf = warp::squareToCosineHemispherePdf(out.wo);
    if (!(out.pdf > 0.f)) return false;
    out.weight = orenNayar(si, wi, out.wo) * (Frame::cosTheta(out.wo) / out.pdf);
    out.sampledLobe = BSDFFlag::DiffuseReflection;
    out.eta = 1.f;
    return true;
  }

 private:
  Spectrum orenNayar(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo) const;

  TexturePtr reflectance_, alpha_;
  bool useFastApprox_ = false;
};

Spectrum RoughDiffuse::orenNayar(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo) const {
  const Spectrum rho = reflectance_->eval(si);
  // alpha is an RMS slope (as for Beckmann microfacets); Oren-Nayar's sigma is the standard
  // deviation of the facet angle. Mitsuba 0.6 relates them by sigma = alpha / sqrt(2); we follow
  // it so scenes render alike.
  const float sigma = alpha_->evalFloat(si) * 0.70710678f;
  const float sigma2 = sigma * sigma;

  const float sinI = Frame::sinTheta(wi), sinO = Frame::sinTheta(wo);
  const float cosI = Frame::cosTheta(wi), cosO = Frame::cosTheta(wo);
  // cos(phi_o - phi_i); 0 when either direction is the normal (azimuth undefined, no effect).
  const float cosPhiDiff =
      sinI > 1e-6f && sinO > 1e-6f ? Frame::cosPhi(wi) * Frame::cosPhi(wo) + Frame::sinPhi(wi) * Frame::sinPhi(wo) : 0.f;
  // alpha = max(theta_i, theta_o), beta = min(...), through their sines and tangents.
  const bool iIsLarger = cosI < cosO;
  const float sinAlpha = iIsLarger ? sinI : sinO;
  const float tanBeta = iIsLarger ? sinO / cosO : sinI / cosI;

  if (useFastApprox_) {
    // Oren and Nayar's simplified "qualitative" model: drops the C3 and inter-reflection terms.
    const float A = 1.f - 0.5f * sigma2 / (sigma2 + 0.33f);
    const float B = 0.45f * sigma2 / (sigma2 + 0.09f);
    return rho * (InvPi * (A + B * std::max(0.f, cosPhiDiff) * sinAlpha * tanBeta));
  }

  // Oren and Nayar's full model: L1 (direct illumination of the V-cavities, coefficients C1-C3)
  // plus L2 (one inter-reflection between facets, proportional to rho^2).
  const float thetaI = std::acos(std::clamp(cosI, -1.f, 1.f)), thetaO = std::acos(std::clamp(cosO, -1.f, 1.f));
  const float alpha = std::max(thetaI, thetaO), beta = std::min(thetaI, thetaO);
  const float C1 = 1.f - 0.5f * sigma2 / (sigma2 + 0.33f);
  const float twoBetaOverPi = 2.f * beta * InvPi;
  float C2 = 0.45f * sigma2 / (sigma2 + 0.09f);
  C2 *= cosPhiDiff >= 0.f ? std::sin(alpha) : std::sin(alpha) - twoBetaOverPi * twoBetaOverPi * twoBetaOverPi;
  const float fourAlphaBetaOverPi2 = 4.f * alpha * beta * InvPi * InvPi;
  const float C3 = 0.125f * sigma2 / (sigma2 + 0.09f) * fourAlphaBetaOverPi2 * fourAlphaBetaOverPi2;
  const float tanHalfSum = std::tan(0.5f * (alpha + beta));

  const float direct = C1 + cosPhiDiff * C2 * tanBeta + (1.f - std::abs(cosPhiDiff)) * C3 * tanHalfSum;
  const float inter = 0.17f * sigma2 / (sigma2 + 0.13f) * (1.f - cosPhiDiff * twoBetaOverPi * twoBetaOverPi);
  return rho * (InvPi * direct) + rho * rho * (InvPi * inter);
}

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "roughdiffuse", lp::RoughDiffuse,
                 "Rough diffuse reflection (Oren-Nayar 1994), front side only.\n"
                 "- reflectance | diffuseReflectance (spectrum or texture, 0.5): albedo\n"
                 "- alpha (float or texture, 0.2): RMS slope of the micro-geometry (sigma = alpha / sqrt(2))\n"
                 "- useFastApprox (boolean, false): the simpler qualitative model instead of the full one\n"
                 "  with its inter-reflection term\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance above 1 to 0.99 (with a warning)")
