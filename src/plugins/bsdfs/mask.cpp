// Opacity mask (leaves, fences): the nested BSDF scaled by the opacity colour, plus a Null lobe
// that passes light straight through (wo = -wi) with weight 1 - opacity, as Mitsuba 0.6's `mask`.
// Sampling picks the nested BSDF with probability lum(opacity) (Rec. 709 luminance) and divides
// each lobe's weight by its probability, so colour opacities stay unbiased.
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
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
    if (opacity_->isConstant() && !isValidRadiance(opacity_->mean()))
      props.fail("opacity", "\"opacity\" must not be negative");
    // Above 1 it is scaled below 1 with a warning (core/bsdf/energy.h), as Mitsuba 0.6 does.
    opacity_ = ensureEnergyConservation(props, "opacity", opacity_);
    // The pass-through side is not one-sided even if the nested BSDF is.
    flags_ = nested_->flags() | BSDFFlag::Null | (opacity_->isConstant() ? 0u : uint32_t(BSDFFlag::SpatiallyVarying));
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return nested_->albedo(si) * opacity(si); }
  std::string toString() const override {
    return "mask[opacity=" + opacity_->toString() + ", " + nested_->toString() + "]";
  }

 protected:
  // The opacity is a colour (Mitsuba 0.6): negative channels count as 0.
  Spectrum opacity(const SurfaceInteraction& si) const { return glm::max(opacity_->eval(si), Spectrum(0.f)); }
  // The nested lobe is chosen with probability lum(opacity), a scalar for the colour.
  static float nestedProbability(const Spectrum& opacity) { return clamp01(luminance(opacity)); }

  // The Null lobe is a delta (wo = -wi exactly), so eval and pdf only see the nested BSDF: its
  // value scaled by the colour, its density by the probability of choosing it.
  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    const Spectrum a = opacity(si);
    return isBlack(a) ? Spectrum(0.f) : TwoSidedAccess::eval(*nested_, si, wi, wo, m) * a;
  }
  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    const float prob = nestedProbability(opacity(si));
    return prob > 0.f ? TwoSidedAccess::pdf(*nested_, si, wi, wo, m) * prob : 0.f;
  }
  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode m,
                   BSDFSample& out) const override {
    const Spectrum a = opacity(si);
    const float prob = nestedProbability(a);
    if (uLobe >= prob) {
      // Straight through with weight (1 - opacity) / (1 - prob), per channel.
      if (!(prob < 1.f)) return false;  // uLobe < 1 always; only reached through round-off
      out.wo = -wi;
      out.pdf = 1.f;  // delta lobe (see BSDFSample::pdf)
      out.weight = glm::max(Spectrum(1.f) - a, Spectrum(0.f)) / (1.f - prob);
      out.sampledLobe = BSDFFlag::Null;
      out.eta = 1.f;
      return true;
    }
    // Reuse uLobe for the nested lobe choice, rescaled to [0, 1).
    if (!TwoSidedAccess::sample(*nested_, si, wi, std::min(uLobe / prob, OneMinusEpsilon), u, m, out)) return false;
    // weight = opacity f cos / (prob pdf); a smooth sample's density scales by prob.
    out.weight *= a / prob;
    if (!out.isDelta()) out.pdf *= prob;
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
                 "- opacity (float, spectrum or texture, 0.5): weight of the nested BSDF (a colour); its luminance is the\n"
                 "  probability of sampling it, and 1 - opacity the weight of the pass-through lobe\n"
                 "- (bsdf child): the BSDF of the opaque part\n"
                 "- ensureEnergyConservation (boolean, true): scale an opacity above 1 below 1 (with a warning)")
