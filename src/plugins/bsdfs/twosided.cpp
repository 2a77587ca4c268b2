// Makes a one-sided BSDF two-sided: on the back side, both directions are mirrored through the
// surface and the nested BSDF (or a second one for the back) is evaluated there.
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/plugin/plugin.h"

namespace lp {
namespace {

class TwoSided final : public BSDF {
 public:
  explicit TwoSided(const Properties& props) {
    readEnsureEnergyConservation(props);  // accepted as in Mitsuba; twosided has nothing to scale
    auto nested = props.children(ObjectKind::BSDF);
    if (nested.empty() || nested.size() > 2)
      throw LoadError(props.location(), "twosided needs one nested BSDF (or two: front and back)");
    front_ = std::dynamic_pointer_cast<const BSDF>(nested[0]);
    back_ = nested.size() == 2 ? std::dynamic_pointer_cast<const BSDF>(nested[1]) : front_;
    for (const auto* b : {front_.get(), back_.get()})
      if (b->flags() & BSDFFlag::Transmission)
        throw LoadError(props.location(), "twosided cannot wrap a BSDF that transmits light (" + b->toString() + ")");
    flags_ = (front_->flags() | back_->flags()) & ~uint32_t(BSDFFlag::FrontSideOnly);
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return front_->albedo(si); }
  std::string toString() const override {
    return "twosided[" + front_->toString() + (back_ != front_ ? ", back=" + back_->toString() : "") + "]";
  }

 protected:
  static Vec3 mirror(const Vec3& v) { return {v.x, v.y, -v.z}; }

  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    if (Frame::cosTheta(wi) >= 0.f) return TwoSidedAccess::eval(*front_, si, wi, wo, m);
    return TwoSidedAccess::eval(*back_, si, mirror(wi), mirror(wo), m);
  }
  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    if (Frame::cosTheta(wi) >= 0.f) return TwoSidedAccess::pdf(*front_, si, wi, wo, m);
    return TwoSidedAccess::pdf(*back_, si, mirror(wi), mirror(wo), m);
  }
  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode m,
                   BSDFSample& out) const override {
    if (Frame::cosTheta(wi) >= 0.f) return TwoSidedAccess::sample(*front_, si, wi, uLobe, u, m, out);
    if (!TwoSidedAccess::sample(*back_, si, mirror(wi), uLobe, u, m, out)) return false;
    out.wo = mirror(out.wo);
    return true;
  }

 private:
  std::shared_ptr<const BSDF> front_, back_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "twosided", lp::TwoSided,
                 "Two-sided wrapper: the nested BSDF answers on both sides of the surface.\n"
                 "- (bsdf child): the BSDF for the front side; a second child is used for the back side")
