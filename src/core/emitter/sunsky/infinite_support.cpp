#include "core/emitter/sunsky/infinite_support.h"
#include "core/math/frame.h"
#include "core/math/warp.h"

namespace lp {

Ray rayFromSceneDisk(const SceneSphere& sphere, const Vec3& toSky, const Point2& uPos) {
  Vec3 s, t;
  coordinateSystem(toSky, s, t);
  const Point2 disk = warp::squareToUniformDisk(uPos) * sphere.radius;
  Ray ray;
  ray.o = sphere.center + sphere.radius * toSky + disk.x * s + disk.y * t;
  ray.d = -toSky;
  return ray;
}

Point3 pointBeyondScene(const SceneSphere& sphere, const Point3& ref, const Vec3& d) {
  const float reach = 2.f * sphere.radius + glm::length(ref - sphere.center) + 1.f;
  return ref + reach * d;
}

}  // namespace lp
