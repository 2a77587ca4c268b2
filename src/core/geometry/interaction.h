// A ray-surface hit with everything shading needs. It is plain geometry (points, normals,
// frames, uv) plus a pointer to the shape that was hit, so it has a layer of its own just above
// math, below everything that takes it: textures, BSDFs, emitters, shapes and the accel. The
// hit's BSDF and emitter are its shape's: si.shape->bsdf(), si.shape->emitter().
#pragma once
#include "core/math/frame.h"
#include "core/math/vec.h"

namespace lp {

class Shape;

struct SurfaceInteraction {
  Point3 p{0.f};
  float t = Infinity;
  Normal3 ng{0, 0, 1};  // geometric normal, unit length, as the mesh winding defines it
  Frame shading;        // shading frame: interpolated normal (or ng), tangents from dpdu
  Point2 uv{0.f};
  Vec3 dpdu{0.f}, dpdv{0.f};  // surface tangents (for anisotropy and bump mapping)
  Vec3 wi{0.f};               // direction towards the ray origin, in the shading frame
  const Shape* shape = nullptr;
  uint32_t primIndex = 0;

  bool isValid() const { return shape != nullptr; }
  Vec3 toLocal(const Vec3& v) const { return shading.toLocal(v); }
  Vec3 toWorld(const Vec3& v) const { return shading.toWorld(v); }
  // The geometric normal in the shading frame (for the adjoint shading-normal correction).
  Vec3 ngLocal() const { return shading.toLocal(ng); }
};

}  // namespace lp
