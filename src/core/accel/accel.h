// Ray queries against the scene's shapes. The only module that includes Embree.
#pragma once
#include "core/math/vec.h"
#include <memory>
#include <vector>

namespace lp {

class Shape;

struct RayHit {
  float t = Infinity;
  uint32_t shapeIndex = 0;
  uint32_t primIndex = 0;
  Point2 b{0.f};  // barycentrics (triangles) or the analytic shape's uv
};

class Accel {
 public:
  explicit Accel(const std::vector<std::shared_ptr<Shape>>& shapes);
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  // Nearest hit with tMin < t < tMax.
  bool intersect(const Ray& ray, RayHit& hit) const;
  // Any hit with tMin < t < tMax.
  bool occluded(const Ray& ray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
