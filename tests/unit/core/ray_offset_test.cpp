// Spawned rays never hit the surface they leave, at any scene scale and grazing angle
// (Waechter and Binder's offset is relative to the coordinates' magnitude).
#include "core/accel/accel.h"
#include "core/accel/ray_offset.h"
#include "core/math/rng.h"
#include "core/plugin/plugin.h"
#include "core/shape/shape.h"
#include <gtest/gtest.h>

namespace {

TEST(RayOffset, NoSelfIntersectionAtLargeScales) {
  for (float scale : {1e-3f, 1.f, 1e3f, 1e5f}) {
    lp::Properties p("rectangle");
    p.setTransform("toWorld", lp::Transform::translate(lp::Vec3(3.f * scale, -2.f * scale, 7.f * scale)) *
                                  lp::Transform::rotate(lp::Vec3(1, 1, 0), 33.f) * lp::Transform::scale(lp::Vec3(scale)));
    auto shape = std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, "rectangle", p));
    lp::Accel accel({shape});
    lp::PCG32 rng(5, 9);
    int selfHits = 0;
    for (int i = 0; i < 2000; ++i) {
      lp::PositionSample ps;
      shape->samplePosition({rng.nextFloat(), rng.nextFloat()}, ps);
      lp::SurfaceInteraction si;
      si.p = ps.p;
      si.ng = ps.n;
      // Directions from grazing to normal, on both sides.
      lp::Vec3 t, b;
      lp::coordinateSystem(ps.n, t, b);
      const float c = 1e-3f + rng.nextFloat();
      const lp::Vec3 d = glm::normalize(t + (i % 2 ? c : -c) * ps.n);
      lp::RayHit hit;
      if (accel.intersect(lp::spawnRay(si, d), hit)) ++selfHits;
    }
    EXPECT_EQ(selfHits, 0) << "scale " << scale;
  }
}

TEST(RayOffset, ConnectionRaysReachTheirTarget) {
  lp::Properties p("rectangle");
  auto shape = std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, "rectangle", p));
  lp::Accel accel({shape});
  // Two points on the same plane see each other only along the plane: no hit in between.
  const lp::Ray r = lp::spawnRayBetween({-0.5f, 0.f, 0.f}, {0, 0, 1}, {0.5f, 0.3f, 0.f}, {0, 0, 1});
  EXPECT_FALSE(accel.occluded(r));
  EXPECT_GT(r.tMax, 0.5f);
}

}  // namespace
