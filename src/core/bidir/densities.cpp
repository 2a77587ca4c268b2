#include "core/bidir/densities.h"
#include "core/emitter/emitter.h"
#include "core/scene/scene.h"

namespace lp {
namespace bidir {

double pdfEmission(const Emitter& e, const PathVertex& origin, const PathVertex& next) {
  const Vec3 d = directionBetween(origin, next);  // direction the light travels
  float pdfPos = 0.f, pdfDir = 0.f;
  e.pdfRay(origin.p(), origin.ng(), d, pdfPos, pdfDir);
  if (e.isInfinite()) {
    // The ray's origin is uniform on the disk facing the scene: per unit area at `next` that
    // is the disk density times the cosine at `next` (no distance falloff).
    const double cosNext = next.hasNormal() ? std::abs(double(glm::dot(next.ng(), d))) : 1.0;
    return double(pdfPos) * cosNext;
  }
  return solidAngleToArea(pdfDir, origin, next);
}

double pdfEmitterOrigin(const Scene& scene, const Emitter& e, const PathVertex& origin, const PathVertex& next) {
  const double pmf = scene.emitterPmf(e);
  if (e.flags() & EmitterFlag::DeltaPosition) return pmf;  // a point: position density 1 by convention
  if (e.isInfinite()) {
    if (e.flags() & EmitterFlag::DeltaDirection) return pmf;  // one direction: density 1 by convention
    EmitterDirectSample ds;
    ds.d = origin.toSky;
    ds.p = next.p() + origin.toSky;
    ds.n = -origin.toSky;
    ds.dist = Infinity;
    return pmf * double(e.pdfDirect(next.p(), ds));
  }
  // A surface emitter: the next-event density from `next`, converted to area at `origin`.
  EmitterDirectSample ds;
  ds.p = origin.p();
  ds.n = origin.ng();
  const Vec3 d = origin.p() - next.p();
  const float dist = glm::length(d);
  if (!(dist > 0.f)) return 0.0;
  ds.d = d / dist;
  ds.dist = dist;
  const double pdfSolidAngle = e.pdfDirect(next.p(), ds);
  const double pdfArea = solidAngleToArea(pdfSolidAngle, next, origin);
  if (pdfArea > 0.0) return pmf * pdfArea;
  float pdfPos = 0.f, pdfDir = 0.f;  // seen from behind: fall back to the ray's position density
  e.pdfRay(origin.p(), origin.ng(), -ds.d, pdfPos, pdfDir);
  return pmf * double(pdfPos);
}

double pdfNext(const Scene& scene, const PathVertex* prev, const PathVertex& cur, const PathVertex& next,
               TransportMode mode) {
  switch (cur.kind) {
    case VertexKind::Sensor: {
      const Ray ray{cur.p(), directionBetween(cur, next), 0.f, Infinity};
      float pdfPos = 0.f, pdfDir = 0.f;
      scene.sensor().pdfWe(ray, pdfPos, pdfDir);
      return solidAngleToArea(pdfDir, cur, next);
    }
    case VertexKind::Emitter:
      return cur.emitter ? pdfEmission(*cur.emitter, cur, next) : 0.0;
    case VertexKind::Environment:
      return 0.0;
    case VertexKind::Surface: {
      if (!prev || !cur.bsdf) return 0.0;
      const Vec3 wi = cur.si.toLocal(directionBetween(cur, *prev));
      const Vec3 wo = cur.si.toLocal(directionBetween(cur, next));
      return solidAngleToArea(cur.bsdf->pdf(cur.si, wi, wo, mode), cur, next);
    }
  }
  return 0.0;
}

}  // namespace bidir
}  // namespace lp
