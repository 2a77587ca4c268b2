// A vertex of a sensor or emitter subpath, as bidirectional methods (bdpt, pcbpt) store it.
// Densities are per unit area at this vertex (per solid angle for vertices at infinity), in
// double, following Veach's thesis (sec. 10.2): pdfFwd is the density with which this
// subpath's own walk generated the vertex, pdfRev the density with which the walk from the
// other end would have generated it.
#pragma once
#include "core/emitter/emitter.h"
#include "core/geometry/interaction.h"
#include "core/math/vec.h"
#include <cstdint>

namespace lp {

class BSDF;
class Emitter;

namespace bidir {

enum class VertexKind : uint8_t {
  Sensor,       // the sensor's position (z_0)
  Emitter,      // the start of an emitter subpath (y_0): a point on a light, or a light at infinity
  Surface,      // a ray hit (may itself be emissive)
  Environment,  // a sensor ray that left the scene: the emitters at infinity
};

struct PathVertex {
  VertexKind kind = VertexKind::Surface;
  // The walk scattered at this vertex with a delta lobe: no connection may end here.
  bool delta = false;
  // Position and geometric normal for every kind with a position; the full shading frame and
  // wi (towards the previous vertex of this subpath) for surfaces. Zero normal: a point.
  SurfaceInteraction si;
  // Environment vertices and emitters at infinity: the unit direction from the scene towards the sky.
  Vec3 toSky{0.f};
  const Emitter* emitter = nullptr;  // Emitter vertices; emissive surfaces
  const BSDF* bsdf = nullptr;        // Surface vertices
  // Sensor subpath: We * prod(f cos) / prod(pdf) up to here. Emitter subpath: Le * prod / prod;
  // for y_0 it is 1 / (selection pmf * position density), for an emitter at infinity
  // 1 / (selection pmf * direction density); its Le is evaluated when connecting.
  Spectrum beta{0.f};
  double pdfFwd = 0.0, pdfRev = 0.0;

  bool atInfinity() const;
  const Point3& p() const { return si.p; }
  const Normal3& ng() const { return si.ng; }
  bool hasNormal() const { return si.ng != Normal3(0.f); }
};

// These run several times per strategy: inline (the profile showed the calls).
inline bool PathVertex::atInfinity() const {
  return kind == VertexKind::Environment || (kind == VertexKind::Emitter && emitter && emitter->isInfinite());
}

// Unit direction from vertex `from` towards vertex `to` (towards the sky for `to` at infinity,
// away from it for `from` at infinity).
inline Vec3 directionBetween(const PathVertex& from, const PathVertex& to) {
  if (to.atInfinity()) return to.toSky;
  if (from.atInfinity()) return -from.toSky;
  const Vec3 d = to.p() - from.p();
  const float len = glm::length(d);
  return len > 0.f ? d / len : Vec3(0.f);
}

// A solid-angle density at `from` towards `to`, converted to an area density at `to`
// (Veach's thesis, eq. 8.10: p_A = p_sigma |cos theta_to| / d^2). Vertices at infinity keep the
// solid-angle density.
inline double solidAngleToArea(double pdfSolidAngle, const PathVertex& from, const PathVertex& to) {
  if (to.atInfinity()) return pdfSolidAngle;
  const Vec3 d = to.p() - from.p();
  const double dist2 = double(glm::dot(d, d));
  if (!(dist2 > 0.0)) return 0.0;
  double cosTo = 1.0;
  if (to.hasNormal()) cosTo = std::abs(double(glm::dot(to.ng(), d))) / std::sqrt(dist2);
  return pdfSolidAngle * cosTo / dist2;
}

}  // namespace bidir
}  // namespace lp
