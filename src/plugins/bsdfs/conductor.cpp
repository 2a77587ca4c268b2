// Smooth conductor (polished metal): mirror reflection weighted by the exact conductor Fresnel
// term. One-sided, like Mitsuba 0.6's `conductor` (wrap it in `twosided` for both sides).
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/bsdf/fresnel.h"
#include "core/bsdf/ior.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

// Reads material / eta / k / extEta as Mitsuba 0.6 does: eta and k default to the named
// material's values, and both are divided by the exterior index. Shared with roughconductor in
// spirit, but kept here so each plugin stays one file.
void readConductorIOR(const Properties& props, Spectrum& eta, Spectrum& k) {
  const std::string material = props.getString("material", "Cu");
  Spectrum materialEta(0.f), materialK(1.f);
  if (!lookupConductor(material, materialEta, materialK)) {
    std::string names;
    for (const auto& n : knownConductorNames()) names += (names.empty() ? "" : ", ") + n;
    props.fail("material", "unknown conductor \"" + material + "\"; known materials: " + names);
  }
  const float extEta = lookupIOR(props, "extEta", "air");
  eta = props.getColor("eta", materialEta) / extEta;
  k = props.getColor("k", materialK) / extEta;
  if (!(eta.x >= 0.f && eta.y >= 0.f && eta.z >= 0.f && k.x >= 0.f && k.y >= 0.f && k.z >= 0.f))
    props.fail(props.has("eta") ? "eta" : "k", "conductor eta and k must not be negative");
}

class Conductor final : public BSDF {
 public:
  explicit Conductor(const Properties& props) {
    readConductorIOR(props, eta_, k_);
    reflectance_ =
        ensureEnergyConservation(props, "specularReflectance", getTexture(props, "specularReflectance", 1.f));
    flags_ = BSDFFlag::DeltaReflection | BSDFFlag::FrontSideOnly |
             (reflectance_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override {
    return reflectance_->eval(si) * fresnelConductor(1.f, eta_, k_);
  }
  std::string toString() const override {
    auto str = [](const Spectrum& s) {
      return "(" + std::to_string(s.x) + ", " + std::to_string(s.y) + ", " + std::to_string(s.z) + ")";
    };
    return "conductor[eta=" + str(eta_) + ", k=" + str(k_) + ", specularReflectance=" + reflectance_->toString() + "]";
  }

 protected:
  Spectrum evalLocal(const SurfaceInteraction&, const Vec3&, const Vec3&, TransportMode) const override {
    return Spectrum(0.f);
  }
  float pdfLocal(const SurfaceInteraction&, const Vec3&, const Vec3&, TransportMode) const override { return 0.f; }

  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float, const Point2&, TransportMode,
                   BSDFSample& out) const override {
    if (Frame::cosTheta(wi) <= 0.f) return false;
    out.wo = reflect(wi);
    out.pdf = 1.f;  // delta lobe (see BSDFSample::pdf)
    out.weight = reflectance_->eval(si) * fresnelConductor(Frame::cosTheta(wi), eta_, k_);
    out.sampledLobe = BSDFFlag::DeltaReflection;
    out.eta = 1.f;
    return true;
  }

 private:
  Spectrum eta_, k_;  // relative to the exterior medium
  TexturePtr reflectance_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "conductor", lp::Conductor,
                 "Smooth conductor: specular reflection with the exact conductor Fresnel term (front side only).\n"
                 "- material (string, \"Cu\"): named conductor; \"none\" is a perfect mirror\n"
                 "- eta (spectrum, from material): real part of the conductor's IOR\n"
                 "- k (spectrum, from material): imaginary part (absorption coefficient)\n"
                 "- extEta (float or material name, \"air\"): IOR of the exterior dielectric\n"
                 "- specularReflectance (spectrum or texture, 1): factor on the reflected component\n"
                 "- ensureEnergyConservation (boolean, true): scale a specularReflectance above 1 below 1 (with a warning)")
