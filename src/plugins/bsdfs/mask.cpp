// Opacity mask (leaves, fences): with probability `opacity` the nested BSDF scatters, otherwise
// light passes straight through as if the surface were not there (a Null lobe, wo = -wi).
// Parameters as Mitsuba 0.6's `mask`.
#include "core/bsdf/bsdf.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class Mask final : public BSDF {
 public:
  explicit Mask(const Properties& props) {
    auto nested = props.children(ObjectKind::BSDF);
    if (nested.size() != 1) throw LoadError(props.location(), "mask needs exactly one nested BSDF");
    nested_ = std::dynamic_pointer_cast<const BSDF>(nested[0]);
    opacity_ = getTexture(props, "opacity", 0.5f);
    if (opacity_->isConstant() && (opacity_->maximum() > 1.f || opacity_->mean().x < 0.f))
      props.fail("opacity", "\"opacity\" must lie in [0, 1]");
    // The pass-through side is not one-sided even if the nested BSDF is.
    flags_ = nested_->flags() | BSDFFlag::Null | (opacity_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return nested_->albedo(si) * opacity(si); }
  std::string toString() const override {
    return "mask[opacity=" + opacity_->toString() + ", " + nested_->toString() + "]";
  }

 protected:
  float opacity(const SurfaceInteraction& si) const { return clamp01(opacity_->evalFloat(si)); }

  // The Null lobe is a delta (wo = -wi exactly), so eval and pdf only see the scaled nested BSDF.
  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    const float a = opacity(si);
    return a > 0.f ? TwoSidedAccess::eval(*nested_, si, wi, wo, m) * a : Spectrum(0.f);
  }
  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    const float a = opacity(si);
    return a > 0.f ? TwoSidedAccess::pdf(*nested_, si, wi, wo, m) * a : 0.f;
  }
  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode m,
                   BSDFSample& out) const override {
    const float a = opacity(si);
    if (uLobe >= a) {
      // Straight through: weight (1 - a) / (1 - a) = 1.
      out.wo = -wi;
      out.pdf = 1.f;  // delta lobe (see BSDFSample::pdf)
      out.weight = Spectrum(1.f);
      out.sampledLobe = BSDFFlag::Null;
      out.eta = 1.f;
      return true;
    }
    // Reuse uLobe for the nested lobe choice, rescaled to [0, 1).
    if (!TwoSidedAccess::sample(*nested_, si, wi, std::min(uLobe / a, OneMinusEpsilon), u, m, out)) return false;
    // weight = a f cos / (a pdf): unchanged. The density of a smooth sample scales by a.
    if (!out.isDelta()) out.pdf *= a;
    return true;
  }

 private:
  std::shared_ptr<const BSDF> nested_;
  TexturePtr opacity_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "mask", lp::Mask,
                 "Opacity mask: blends the nested BSDF with a transparent pass-through (Null) lobe.\n"
                 "- opacity (float, spectrum or texture, 0.5): probability that the nested BSDF scatters\n"
                 "- (bsdf child): the BSDF of the opaque part")
