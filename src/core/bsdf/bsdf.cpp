#include "core/bsdf/bsdf.h"

namespace lp {

float BSDF::shadingNormalCorrection(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo) {
  const Vec3 ng = si.ngLocal();
  const float num = std::abs(Frame::cosTheta(wi)) * absDot(wo, ng);
  const float den = absDot(wi, ng) * std::abs(Frame::cosTheta(wo));
  return den > 0.f ? num / den : 0.f;
}

Spectrum BSDF::eval(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const {
  Spectrum f = evalLocal(si, wi, wo, mode);
  if (mode == TransportMode::Importance) f *= shadingNormalCorrection(si, wi, wo);
  return f;
}

float BSDF::pdf(const SurfaceInteraction& si, const Vec3& wi, const Vec3& wo, TransportMode mode) const {
  return pdfLocal(si, wi, wo, mode);
}

bool BSDF::sample(const SurfaceInteraction& si, const Vec3& wi, float uLobe, const Point2& u, TransportMode mode,
                  BSDFSample& out) const {
  out = BSDFSample{};
  if (!sampleLocal(si, wi, uLobe, u, mode, out)) return false;
  if (mode == TransportMode::Importance) out.weight *= shadingNormalCorrection(si, wi, out.wo);
  return !isBlack(out.weight);
}

}  // namespace lp
