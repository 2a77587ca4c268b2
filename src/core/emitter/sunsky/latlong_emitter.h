// An emitter at infinity whose radiance is a LatLongMap: `envmap` loads the map from a file,
// `sunsky` bakes it from the sky and sun models. Directions are importance-sampled by
// luminance * sin(theta); emitted rays start on the scene disk (infinite_support.h).
#pragma once
#include "core/emitter/emitter.h"
#include "core/emitter/sunsky/infinite_support.h"
#include "core/emitter/sunsky/latlong_map.h"
#include <string>

namespace lp {

class LatLongEmitter : public Emitter {
 public:
  LatLongEmitter(LatLongMap map, float samplingWeight);

  Spectrum sampleDirect(const Point3& ref, const Point2& u, EmitterDirectSample& ds) const override;
  float pdfDirect(const Point3& ref, const EmitterDirectSample& ds) const override;
  Spectrum evalEnvironment(const Vec3& d) const override { return map_.eval(d); }
  Spectrum sampleRay(const Point2& uPos, const Point2& uDir, EmitterRaySample& rs) const override;
  void pdfRay(const Point3& p, const Normal3& n, const Vec3& d, float& pdfPos, float& pdfDir) const override;
  // Power entering the scene: the radiance integrated over all directions times the scene
  // disk's area (pi R^2), times samplingWeight.
  Spectrum power() const override;
  void setSceneBounds(const Point3& center, float radius) override;

  const LatLongMap& map() const { return map_; }

 protected:
  LatLongMap map_;
  SceneSphere sphere_;
  float samplingWeight_ = 1.f;
};

}  // namespace lp
