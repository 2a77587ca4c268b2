// Ray queries against the scene's shapes. The only module that includes Embree.
#pragma once
#include "core/math/vec.h"
#include <cstdint>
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
  // The same for n rays at once (Embree's stream query, rtcOccluded1M): blocked[i] = 1 when
  // rays[i] is occluded. For many rays from one region, e.g. a cache record's visibility.
  void occluded(const Ray* rays, size_t n, uint8_t* blocked) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
