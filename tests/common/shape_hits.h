// Ray hits on one shape through the real accel (Embree for triangles, intersect() for analytic
// shapes), completed by fillInteraction() as a render completes them; and the solid-angle
// density with which Shape::sampleDirect() produces a direction, built from those hits.
#pragma once
#include "core/accel/accel.h"
#include "core/shape/shape.h"
#include <memory>
#include <vector>

namespace lptest {

// One shape and its own accel.
struct ShapeUnderTest {
  std::shared_ptr<lp::Shape> shape;
  std::unique_ptr<lp::Accel> accel;
  explicit ShapeUnderTest(std::shared_ptr<lp::Shape> s) : shape(std::move(s)), accel(new lp::Accel({shape})) {}

  // The nearest hit of `ray`, completed; false on a miss.
  bool hit(const lp::Ray& ray, lp::SurfaceInteraction& si) const {
    lp::RayHit h;
    if (!accel->intersect(ray, h)) return false;
    shape->fillInteraction(ray, h.t, h.primIndex, h.b, si);
    return true;
  }

  // Every hit along the half line from o in unit direction d, nearest first.
  std::vector<lp::SurfaceInteraction> hitsAlong(const lp::Point3& o, const lp::Vec3& d) const {
    std::vector<lp::SurfaceInteraction> hits;
    lp::Ray ray{o, d, 0.f, lp::Infinity};
    lp::SurfaceInteraction si;
    while (hits.size() < 64 && hit(ray, si)) {
      hits.push_back(si);
      // Past this hit: a relative step far below any feature size of the test shapes.
      ray.tMin = si.t * (1.f + 1e-5f) + 1e-6f;
    }
    return hits;
  }

  // The density per solid angle at ref of sampleDirect() producing direction d. Sampling by area
  // can pick any point along d, so their densities add up; a sphere seen from outside samples
  // only its visible cap (one point per direction): pass nearestOnly for it.
  double directDensity(const lp::Point3& ref, const lp::Vec3& d, bool nearestOnly) const {
    double sum = 0.0;
    for (const lp::SurfaceInteraction& si : hitsAlong(ref, d)) {
      sum += shape->pdfDirect(ref, si.p, si.ng);
      if (nearestOnly) break;
    }
    return sum;
  }
};

}  // namespace lptest
