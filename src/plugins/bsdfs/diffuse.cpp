// Lambertian reflection, one-sided like Mitsuba's `diffuse` (wrap it in `twosided` for both sides).
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/math/warp.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class Diffuse final : public BSDF {
 public:
  explicit Diffuse(const Properties& props) {
    // Mitsuba 0.6 accepts both names for the albedo.
    const std::string key = props.has("reflectance") ? "reflectance" : "diffuseReflectance";
    // Above 1 it is scaled below 1 with a warning (core/bsdf/energy.h), as Mitsuba 0.6 does.
    reflectance_ = ensureEnergyConservation(props, key, getTexture(props, key, 0.5f));
    flags_ = BSDFFlag::DiffuseReflection | BSDFFlag::FrontSideOnly |
             (reflectance_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return reflectance_->eval(si); }
  std::string toString() const override { return "diffuse[reflectance=" + reflectance_->toString() + "]"; }

 protected:
  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode) const override {
    if (Frame::cosTheta(wi) <= 0.f || Frame::cosTheta(wo) <= 0.f) return Spectrum(0.f);
    return reflectance_->eval(si) * InvPi;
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
    out.weight = reflectance_->eval(si);  // (R / pi) * cos / (cos / pi)
    out.sampledLobe = BSDFFlag::DiffuseReflection;
    out.eta = 1.f;
    return true;
  }

 private:
  TexturePtr reflectance_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "diffuse", lp::Diffuse,
                 "Lambertian diffuse reflection (front side only).\n"
                 "- reflectance | diffuseReflectance (spectrum or texture, 0.5): albedo in [0, 1]\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance above 1 to 0.99 (with a warning)")
