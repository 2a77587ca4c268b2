// Shared by the emitters at infinity (constant, envmap, sunsky, directional): the scene's
// bounding sphere and the disk that emitted rays start from.
//
// Light tracing from an emitter at infinity needs a finite starting point: a ray that arrives
// from direction `toSky` (pointing from the scene towards the sky) starts on the disk of the
// scene's bounding radius R that faces the scene, centred at center + R * toSky, and travels
// along -toSky. Its position density is 1 / (pi R^2) per unit area of that disk, and the disk's
// normal is the ray direction, so the cosine in Le * cos / (pdfPos * pdfDir) is one.
// (Pharr, Jakob, Humphreys, PBRT 3rd ed., section 14.2.4, "Infinite area lights".)
#pragma once
#include "core/math/vec.h"

namespace lp {

struct SceneSphere {
  Point3 center{0.f};
  float radius = 0.f;  // 0 until setSceneBounds() was called
  bool valid() const { return radius > 0.f && std::isfinite(radius); }
  // Density of the ray origin on the disk, per unit area.
  float diskPdf() const { return valid() ? 1.f / (Pi * radius * radius) : 0.f; }
  // Cross-section of the bounding sphere: converts radiance integrated over directions
  // (irradiance-like units) into the power that enters the scene.
  float diskArea() const { return Pi * radius * radius; }
};

// The ray described above; `uPos` picks the point on the disk.
Ray rayFromSceneDisk(const SceneSphere& sphere, const Vec3& toSky, const Point2& uPos);

// A point standing for "infinitely far along d" as seen from ref: beyond the bounding sphere.
Point3 pointBeyondScene(const SceneSphere& sphere, const Point3& ref, const Vec3& d);

}  // namespace lp
