// Direct sampling of an emitter that sits at one point (point and spot lights): the only
// "sample" is the point itself, with the delta convention pdf = 1.
#pragma once
#include "core/emitter/emitter.h"
#include <cmath>

namespace lp {

// Fills `ds` for the emitter point `p` seen from `ref` and returns the squared distance, the
// inverse-square falloff the caller divides by; 0 when ref coincides with p (no sample).
inline float sampleDeltaPosition(const Point3& p, const Point3& ref, EmitterDirectSample& ds) {
  ds.p = p;
  ds.n = Normal3(0.f);
  ds.d = p - ref;
  const float dist2 = glm::dot(ds.d, ds.d);
  if (!(dist2 > 0.f)) return 0.f;
  ds.dist = std::sqrt(dist2);
  ds.d /= ds.dist;
  ds.pdf = 1.f;
  ds.delta = true;
  return dist2;
}

}  // namespace lp
