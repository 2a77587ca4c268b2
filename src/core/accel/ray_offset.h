// The one place rays are spawned from surfaces. The origin is pushed off the surface along the
// geometric normal by an offset that scales with the coordinates' magnitude (Waechter and
// Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems, ch. 6),
// so no fixed epsilon is needed at any scene scale.
#pragma once
#include "core/geometry/interaction.h"
#include "core/math/vec.h"

namespace lp {

// The scene's size, set by the scene when it is built: the method's two constants (the region
// near the origin where a fixed offset replaces the ulp shift, and that offset) are absolute
// lengths meant for scenes of unit size or larger, so a smaller scene (the Cornell box scaled
// by 1e-4 has an offset of 8% of its size, and bdpt renders it 6.5% dark) scales them by its
// largest coordinate. Scenes of size 1 or more keep them as they are. Process-wide: the scene
// being rendered sets it (one scene renders at a time).
void setRayOffsetScale(float largestCoordinate);

// p moved off the surface with normal ng, to the side that direction d leaves towards.
Point3 offsetRayOrigin(const Point3& p, const Normal3& ng, const Vec3& d);

// A ray leaving the hit in direction d (unit), to infinity.
Ray spawnRay(const SurfaceInteraction& si, const Vec3& d);
// A shadow/connection ray from p0 (normal n0, may be zero for points in space) to p1 (normal n1,
// may be zero): both ends are offset, d is unit and tMax stops just before the far end.
Ray spawnRayBetween(const Point3& p0, const Normal3& n0, const Point3& p1, const Normal3& n1);
// A point from which (or to which) many rays are spawned, with its origin offset to both sides
// computed once: offsetRayOrigin depends on the direction only through the side it leaves
// towards, so spawnRayBetween of two such points gives the very ray of the function above.
struct OffsetPoint {
  Point3 p{0.f}, front{0.f}, back{0.f};  // front: the side ng points to
  Normal3 ng{0.f};
  OffsetPoint() = default;
  OffsetPoint(const Point3& p, const Normal3& ng);
  const Point3& toward(const Vec3& d) const { return glm::dot(ng, d) < 0.f ? back : front; }
};
Ray spawnRayBetween(const OffsetPoint& from, const OffsetPoint& to);
inline Ray spawnRayTo(const SurfaceInteraction& si, const Point3& p1, const Normal3& n1) {
  return spawnRayBetween(si.p, si.ng, p1, n1);
}

}  // namespace lp
