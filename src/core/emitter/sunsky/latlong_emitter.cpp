#include "core/emitter/sunsky/latlong_emitter.h"

namespace lp {

LatLongEmitter::LatLongEmitter(LatLongMap map, float samplingWeight)
    : map_(std::move(map)), samplingWeight_(samplingWeight) {
  flags_ = EmitterFlag::Infinite;
}

Spectrum LatLongEmitter::sampleDirect(const Point3& ref, const Point2& u, EmitterDirectSample& ds) const {
  float samplePdf = 0.f;
  const Vec3 d = map_.sample(u, samplePdf);
  if (!(samplePdf > 0.f)) return Spectrum(0.f);
  ds.d = d;
  ds.p = pointBeyondScene(sphere_, ref, d);
  ds.n = -d;
  ds.dist = Infinity;
  ds.delta = false;
  // Recomputed from the final direction so that value / pdf matches pdfDirect() exactly.
  ds.pdf = map_.pdf(d);
  if (!(ds.pdf > 0.f)) return Spectrum(0.f);
  return map_.eval(d) / ds.pdf;
}

float LatLongEmitter::pdfDirect(const Point3&, const EmitterDirectSample& ds) const { return map_.pdf(ds.d); }

Spectrum LatLongEmitter::sampleRay(const Point2& uPos, const Point2& uDir, EmitterRaySample& rs) const {
  if (!sphere_.valid()) return Spectrum(0.f);
  float pdf = 0.f;
  const Vec3 toSky = map_.sample(uDir, pdf);
  if (!(pdf > 0.f)) return Spectrum(0.f);
  rs.ray = rayFromSceneDisk(sphere_, toSky, uPos);
  rs.n = rs.ray.d;
  rs.pdfPos = sphere_.diskPdf();
  rs.pdfDir = map_.pdf(toSky);
  if (!(rs.pdfDir > 0.f)) return Spectrum(0.f);
  return map_.eval(toSky) / (rs.pdfPos * rs.pdfDir);
}

void LatLongEmitter::pdfRay(const Point3&, const Normal3&, const Vec3& d, float& pdfPos, float& pdfDir) const {
  pdfPos = sphere_.diskPdf();
  pdfDir = map_.pdf(-d);
}

Spectrum LatLongEmitter::power() const {
  // Before the scene bounds are known, a unit disk keeps emitter selection meaningful.
  const float area = sphere_.valid() ? sphere_.diskArea() : Pi;
  return samplingWeight_ * area * map_.integral();
}

void LatLongEmitter::setSceneBounds(const Point3& center, float radius) {
  sphere_.center = center;
  sphere_.radius = radius;
}

}  // namespace lp
