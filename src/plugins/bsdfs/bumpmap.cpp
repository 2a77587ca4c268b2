// Bump mapping: a height texture tilts the shading normal as if the surface were displaced by it,
// and the nested BSDF is evaluated in the tilted frame. Parameters as Mitsuba 0.6's `bumpmap`.
// J. F. Blinn, "Simulation of Wrinkled Surfaces", SIGGRAPH 1978: the displaced surface
// P = p + d(u, v) n has tangents dp/du + (dd/du) n and dp/dv + (dd/dv) n (the term d dn/du is
// dropped: the hit carries no normal derivatives, and bumps are small).
#include "core/bsdf/bsdf.h"
#include "core/bsdf/energy.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"

namespace lp {
namespace {

class BumpMap final : public BSDF {
 public:
  explicit BumpMap(const Properties& props) {
    auto nested = props.children(ObjectKind::BSDF);
    auto textures = props.children(ObjectKind::Texture);
    if (nested.size() != 1) throw LoadError(props.location(), "bumpmap needs exactly one nested BSDF");
    if (textures.size() != 1) throw LoadError(props.location(), "bumpmap needs exactly one nested texture (the height)");
    nested_ = std::dynamic_pointer_cast<const BSDF>(nested[0]);
    height_ = std::dynamic_pointer_cast<const Texture>(textures[0]);
    flags_ = nested_->flags() | BSDFFlag::SpatiallyVarying;
    // Mitsuba 0.6 accepts this key on every BSDF; it has no bounded parameter here.
    readEnsureEnergyConservation(props);
  }

  Spectrum albedo(const SurfaceInteraction& si) const override { return nested_->albedo(si); }
  std::string toString() const override { return "bumpmap[height=" + height_->toString() + ", " + nested_->toString() + "]"; }

  // The shading frame tilted by the height texture's gradient (central differences in uv).
  Frame perturbedFrame(const SurfaceInteraction& si) const;

 protected:
  // Local directions of the outer frame -> local directions of the perturbed frame.
  static Vec3 toPerturbed(const SurfaceInteraction& si, const Frame& f, const Vec3& v) {
    return f.toLocal(si.shading.toWorld(v));
  }
  static Vec3 fromPerturbed(const SurfaceInteraction& si, const Frame& f, const Vec3& v) {
    return si.shading.toLocal(f.toWorld(v));
  }
  static SurfaceInteraction withFrame(const SurfaceInteraction& si, const Frame& f) {
    SurfaceInteraction out = si;
    out.shading = f;
    out.wi = toPerturbed(si, f, si.wi);
    return out;
  }
  // The nested BSDF's cosines are taken about the bumped normal n', the integrator's about the
  // outer shading normal ns. In radiance mode the outer BSDF is f' |wo.n'| / |wo.ns|, so that
  // f |wo.ns| / pdf is the nested sample weight. In importance mode the adjoint of that BSDF
  // (Veach's thesis, sec. 5.3, eq. 5.19) is f' |wi.n'| / |wi.ns| times the correction for ns that
  // BSDF::eval/sample apply on top.
  static float cosineRatio(const Vec3& wi, const Vec3& wo, const Vec3& wiB, const Vec3& woB, TransportMode m) {
    const Vec3& outer = m == TransportMode::Radiance ? wo : wi;
    const Vec3& inner = m == TransportMode::Radiance ? woB : wiB;
    return outer.z != 0.f ? std::abs(inner.z) / std::abs(outer.z) : 0.f;
  }

  Spectrum evalLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    const Frame f = perturbedFrame(si);
    const Vec3 wiB = toPerturbed(si, f, wi), woB = toPerturbed(si, f, wo);
    return TwoSidedAccess::eval(*nested_, withFrame(si, f), wiB, woB, m) * cosineRatio(wi, wo, wiB, woB, m);
  }
  float pdfLocal(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode m) const override {
    // A rotation of the frame preserves solid angle: the density carries over unchanged.
    const Frame f = perturbedFrame(si);
    return TwoSidedAccess::pdf(*nested_, withFrame(si, f), toPerturbed(si, f, wi), toPerturbed(si, f, wo), m);
  }
  bool sampleLocal(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode m,
                   BSDFSample& out) const override {
    const Frame f = perturbedFrame(si);
    const Vec3 wiB = toPerturbed(si, f, wi);
    if (!TwoSidedAccess::sample(*nested_, withFrame(si, f), wiB, uLobe, u, m, out)) return false;
    const Vec3 woB = out.wo;
    out.wo = fromPerturbed(si, f, woB);
    // weight = eval * |wo.ns| / pdf with eval as above: the nested weight f' |wo.n'| / pdf, times
    // |wi.n'| |wo.ns| / (|wi.ns| |wo.n'|) in importance mode.
    if (m == TransportMode::Importance) {
      const float den = std::abs(wi.z) * std::abs(woB.z);
      out.weight *= den > 0.f ? std::abs(wiB.z) * std::abs(out.wo.z) / den : 0.f;
    }
    return true;
  }

 private:
  std::shared_ptr<const BSDF> nested_;
  TexturePtr height_;
};

Frame BumpMap::perturbedFrame(const SurfaceInteraction& si) const {
  // Step in uv for the central differences: small against texture features, large against float
  // round-off of the height values.
  constexpr float h = 1e-3f;
  SurfaceInteraction shifted = si;
  auto heightAt = [&](float du, float dv) {
    shifted.uv = si.uv + Point2(du, dv);
    shifted.p = si.p + du * si.dpdu + dv * si.dpdv;
    // A colour height map acts through its luminance (Rec. 709), as in Mitsuba 0.6.
    return luminance(height_->eval(shifted));
  };
  const float dHdu = (heightAt(h, 0.f) - heightAt(-h, 0.f)) / (2.f * h);
  const float dHdv = (heightAt(0.f, h) - heightAt(0.f, -h)) / (2.f * h);

  const Vec3 n = si.shading.n;
  // Tangents projected into the shading plane, so the unbumped result is the shading normal
  // itself (and not tilted towards the geometric normal of an interpolated mesh).
  Vec3 dpdu = si.dpdu - n * glm::dot(n, si.dpdu);
  Vec3 dpdv = si.dpdv - n * glm::dot(n, si.dpdv);
  if (glm::length(glm::cross(dpdu, dpdv)) < 1e-12f) {
    dpdu = si.shading.s;  // no usable parametrisation: unit tangents of the shading frame
    dpdv = si.shading.t;
  }
  Vec3 bumped = glm::cross(dpdu + n * dHdu, dpdv + n * dHdv);
  const float len = glm::length(bumped);
  if (!(len > 0.f) || !std::isfinite(len)) return si.shading;
  bumped /= len;
  if (glm::dot(bumped, n) < 0.f) bumped = -bumped;
  // Tangent: dp/du of the displaced surface, made orthogonal to the new normal (Gram-Schmidt).
  Vec3 s = dpdu + n * dHdu;
  s -= bumped * glm::dot(bumped, s);
  const float sLen = glm::length(s);
  if (!(sLen > 1e-12f)) return Frame(bumped);
  s /= sLen;
  return Frame(s, glm::cross(bumped, s), bumped);
}

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(bsdf, "bumpmap", lp::BumpMap,
                 "Bump mapping: tilts the shading frame by the gradient of a height texture.\n"
                 "- (texture child): the height (displacement along the normal, in scene units per uv unit);\n"
                 "  its luminance is used\n"
                 "- (bsdf child): the BSDF evaluated in the tilted frame")
