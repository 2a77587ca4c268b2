// Shape sampling: areas, points on the surface, and densities. The solid-angle density of
// sampleDirect must integrate to one over the directions that see the shape; checked by
// Monte Carlo over uniform directions (standard error bound), meshes included (their hits come
// from Embree), and sampleDirect's pdf must equal pdfDirect at the sampled point. That the
// sampled points follow the density is the chi-square tests' job (tests/stat/shape).
//
// Broken variant rejected: Shape::sampleDirect and Shape::pdfDirect both without the division
// by the cosine at the light (so they still agree with each other). The integrals came out as
// rectangle 0.494, cube 0.479 and 0.499, disk 0.814 and 0.557 (4 standard errors 0.02 to
// 0.06), where 1 was expected; the mesh branch used to be identically 1 and let the rectangle
// and the cube pass.
#include "common/shape_hits.h"
#include "core/math/rng.h"
#include "core/math/warp.h"
#include "core/plugin/plugin.h"
#include "core/shape/shape.h"
#include <gtest/gtest.h>

namespace {

std::shared_ptr<lp::Shape> makeShape(const std::string& type, const lp::Transform& toWorld, float radius = 0.f) {
  lp::Properties p(type);
  p.setTransform("toWorld", toWorld);
  if (radius > 0.f) p.setFloat("radius", radius);
  return std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, type, p));
}

struct Case {
  std::string type;
  lp::Transform toWorld;
  float radius;
  double area;
};

std::vector<Case> cases() {
  using lp::Transform;
  using lp::Vec3;
  return {
      {"rectangle", Transform::translate(Vec3(0.2f, 0.1f, 0.f)) * Transform::scale(Vec3(0.5f, 0.25f, 1.f)), 0.f, 4 * 0.5 * 0.25},
      {"cube", Transform::scale(Vec3(0.5f)), 0.f, 6 * 4 * 0.25},
      {"sphere", Transform::translate(Vec3(0.f, 0.3f, 0.f)), 0.6f, 4 * M_PI * 0.36},
      {"disk", Transform::rotate(Vec3(1, 0, 0), 30.f) * Transform::scale(Vec3(0.7f, 0.4f, 1.f)), 0.f, M_PI * 0.7 * 0.4},
  };
}

TEST(ShapeSampling, AreasMatchTheAnalyticValues) {
  for (const Case& c : cases()) {
    auto s = makeShape(c.type, c.toWorld, c.radius);
    EXPECT_NEAR(s->area(), c.area, 1e-5 * c.area) << c.type;
  }
}

TEST(ShapeSampling, SampledPointsLieOnTheSurfaceWithUniformAreaDensity) {
  lp::PCG32 rng(1, 2);
  for (const Case& c : cases()) {
    auto s = makeShape(c.type, c.toWorld, c.radius);
    const lptest::ShapeUnderTest hits(s);
    for (int i = 0; i < 200; ++i) {
      lp::PositionSample ps;
      s->samplePosition({rng.nextFloat(), rng.nextFloat()}, ps);
      EXPECT_NEAR(ps.pdf, 1.0 / c.area, 1e-4 / c.area) << c.type;
      EXPECT_NEAR(glm::length(ps.n), 1.f, 1e-5f);
      // A ray towards the point from just outside along the normal hits it.
      lp::SurfaceInteraction si;
      ASSERT_TRUE(hits.hit(lp::Ray{ps.p + 1e-2f * ps.n, -ps.n, 0.f, 1.f}, si)) << c.type;
      EXPECT_NEAR(si.t, 1e-2f, 1e-4f) << c.type;
    }
  }
}

TEST(ShapeSampling, DirectDensityIntegratesToOneAndMatchesPdfDirect) {
  lp::PCG32 rng(7, 3);
  // Off every face's plane: from a point in the plane of a face (the cube's y = -0.5 with the
  // reference that used to be here, (1.5, -0.5, 0.8)) that face is seen edge on, sampleDirect
  // fails for its share of the area and the density integrates to 5/6, not 1.
  const lp::Point3 refs[] = {{0.1f, 0.2f, 2.0f}, {1.5f, -0.6f, 0.8f}};
  for (const Case& c : cases()) {
    auto s = makeShape(c.type, c.toWorld, c.radius);
    for (const lp::Point3& ref : refs) {
      // Consistency at sampled points.
      for (int i = 0; i < 100; ++i) {
        lp::PositionSample ps;
        float pdf = 0.f;
        if (!s->sampleDirect(ref, {rng.nextFloat(), rng.nextFloat()}, ps, pdf)) continue;
        EXPECT_NEAR(s->pdfDirect(ref, ps.p, ps.n), pdf, 1e-3f * pdf) << c.type;
      }
      // Integral over directions: E[density of the direction / uniform pdf], uniform
      // directions; the density is read from the shape's ray hits (Embree for meshes).
      const lptest::ShapeUnderTest hits(s);
      const bool nearestOnly = c.type == "sphere";  // both references are outside it
      const int n = 200000;
      double sum = 0, sum2 = 0;
      for (int i = 0; i < n; ++i) {
        const lp::Vec3 d = lp::warp::squareToUniformSphere({rng.nextFloat(), rng.nextFloat()});
        const double v = hits.directDensity(ref, d, nearestOnly) / lp::warp::squareToUniformSpherePdf();
        sum += v;
        sum2 += v * v;
      }
      const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      EXPECT_NEAR(mean, 1.0, 4.0 * se + 1e-6) << c.type;
    }
  }
}

}  // namespace
