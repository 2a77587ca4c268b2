// Thin dielectric slab (window pane): the interreflections between its two parallel faces are
// summed in closed form, and transmitted light leaves in its original direction.
// Parameters as Mitsuba 0.6's `thindielectric`.
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "core/plugin/plugin.h"
#include "core/bsdf/specular_factors.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class ThinDielectric final : public BSDF {
 public:
  explicit ThinDielectric(const Properties& props) {
    const float intIOR = lookupIOR(props, "intIOR", "bk7");
    const float extIOR = lookupIOR(props, "extIOR", "air");
    eta_ = intIOR / extIOR;
    const SpecularFactors factors = readSpecularFactors(props);
    reflectance_ = factors.reflectance;
    transmittance_ = factors.transmittance;
    const bool reflects = factors.reflects, transmits = factors.transmits;
    // The transmitted direction is unchanged, but the light is attenuated, so the lobe is a delta
    // transmission rather than a Null (pass-through) lobe.
    flags_ = (reflects ? uint32_t(BSDFFlag::DeltaReflection) : 0u) |
             (transmits ? uint32_t(BSDFFlag::DeltaTransmission) : 0u) |
             (reflectance_->isConstant() && transmittance_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  // Reflectance of the slab: with R the single-interface Fresnel term and T = 1 - R, the paths
  // that bounce 2k times inside sum to R + T^2 R / (1 - R^2) (a geometric series; both faces see
  // the same angle, so the same R). Transmission is 1 minus that (no absorption in the slab).
  static float slabReflectance(float cosThetaI, float eta) {
    const float R = fresnelDielectric(std::abs(cosThetaI), eta);
    const float T = 1.f - R;
    return R < 1.f ? R + T * T * R / (1.f - R * R) : 1.f;
  }

  Spectrum albedo(const SurfaceInteraction& si) const override {
    return glm::max(reflectance_->eval(si), transmittance_->eval(si));
  }
  std::string toString() const override {
    return "thindielectric[eta=" + std::to_string(eta_) + ", specularReflectance=" + reflectance_->toString() +
           ", specularTransmittance=" + transmittance_->toString() + "]";
  }

 protected:
  Spectrum evalLocal(const SurfaceInteraction&, const Vec3&, const Vec3&, TransportMode) const override {
    return Spectrum(0.f);
  }
  float pdfLocal(const SurfaceInteraction&, const Vec3&, const Vec3&, TransportMode) const override { return 0.f; }

  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2&, TransportMode,
                   BSDFSample& out) const override {
    const float R = slabReflectance(Frame::cosTheta(wi), eta_);
    const Spectrum reflectWeight = R * reflectance_->eval(si);
    const Spectrum transmitWeight = (1.f - R) * transmittance_->eval(si);
    const float pr = luminance(reflectWeight), pt = luminance(transmitWeight);
    if (!(pr + pt > 0.f)) return false;
    const float probReflect = pr / (pr + pt);
    out.pdf = 1.f;  // delta lobe (see BSDFSample::pdf)
    out.eta = 1.f;  // the light leaves into the medium it came from
    if (uLobe < probReflect) {
      out.wo = reflect(wi);
      out.weight = reflectWeight / probReflect;
      out.sampledLobe = BSDFFlag::DeltaReflection;
    } else {
      out.wo = -wi;
      out.weight = transmitWeight / (1.f - probReflect);
      out.sampledLobe = BSDFFlag::DeltaTransmission;
    }
    return true;
  }

 private:
  float eta_ = 1.5f;
  TexturePtr reflectance_, transmittance_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "thindielectric", lp::ThinDielectric,
                 "Thin dielectric slab: specular reflection with the slab's interreflections, straight transmission.\n"
                 "- intIOR (float or material name, \"bk7\"): interior index of refraction\n"
                 "- extIOR (float or material name, \"air\"): exterior index of refraction\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the reflected component\n"
                 "- specularTransmittance (spectrum or texture, 1): factor on the transmitted component\n"
                 "- ensureEnergyConservation (boolean, true): scale a reflectance or transmittance above 1 below 1 (with a warning)")
