// Chi-square tests of Shape::sampleDirect(): the directions from a reference point towards
// the sampled points against the solid-angle density read from the shape's ray hits (the sum of
// pdfDirect() over every point along a direction, since sampling by area may pick any of them).
// The cases the emitter tests leave out: a mesh whose triangles differ in area (the rectangle's
// two are equal, so picking triangles uniformly would pass there), the disk, and a sphere seen
// from inside (which samples by area, not by the visible cone).
//
// Broken variants rejected (made in the source, run, reverted; the emitter and unit tests
// passed with all three):
// - triangles picked with equal probability instead of by area: chi2 12203 (dof 24) and 2633
//   (dof 10), p-value 0;
// - the disk's radius drawn linearly (r = u, not sqrt(u)): chi2 74037 (dof 27) and 14420 (dof 6);
// - the sphere's inside test removed (cone sampling from inside): chi2 2.2e5 and 1.2e7 (dof 199).
#include "common/shape_hits.h"
#include "core/math/rng.h"
#include "core/plugin/plugin.h"
#include "stat/common/chi2.h"
#include <boost/math/distributions/chi_squared.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using lp::Point3;
using lp::Transform;
using lp::Vec3;

constexpr int kChi2Tests = 6;  // the Sidak family of this file

lptest::Chi2Options options(uint64_t seed) {
  lptest::Chi2Options o;
  o.sampleCount = 200000;
  o.testCount = kChi2Tests;
  o.seed = seed;
  o.initialSplits = 16;  // the silhouettes are sharp edges in (cos theta, phi)
  return o;
}

lptest::DirectionSampler directSampler(const lptest::ShapeUnderTest& s, const Point3& ref) {
  lptest::DirectionSampler d;
  d.sample = [&s, ref](const lp::Point2& u, float, Vec3& dir, bool& isDelta) {
    lp::PositionSample ps;
    float pdf = 0.f;
    if (!s.shape->sampleDirect(ref, u, ps, pdf)) return false;
    dir = glm::normalize(ps.p - ref);
    isDelta = false;
    return true;
  };
  d.pdf = [&s, ref](const Vec3& dir) { return s.directDensity(ref, dir, false); };
  return d;
}

void expectChi2(const lptest::ShapeUnderTest& s, const Point3& ref, uint64_t seed, const std::string& what) {
  const lptest::Chi2Result r = lptest::chi2Test(directSampler(s, ref), options(seed));
  std::printf("  %s: chi2 %.1f, dof %d, p-value %.3f (threshold %.2g), pdf integral %.5f, failed %.5f\n", what.c_str(),
              r.statistic, r.degreesOfFreedom, r.pValue, r.threshold, r.pdfIntegral, r.failedFraction);
  EXPECT_TRUE(r.passed) << what << "\n" << r.report;
  EXPECT_NEAR(r.pdfIntegral, 1.0, 2e-3) << what;
  EXPECT_LT(r.failedFraction, 1e-3) << what;
}

std::shared_ptr<lp::Shape> makeShape(const std::string& type, const Transform& toWorld, float radius = 0.f) {
  lp::Properties p(type);
  p.setTransform("toWorld", toWorld);
  if (radius > 0.f) p.setFloat("radius", radius);
  return std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, type, p));
}

TEST(ShapeDirectSampling, MeshWithUnequalTrianglesIsSampledByArea) {
  // A folded strip of three triangles with areas 0.52, 0.24 and 0.40.
  lp::TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0.3f}, {0.1f, 1, 0}, {0.3f, 0.9f, 0.4f}, {-0.8f, 2.2f, 0.9f}};
  m.indices = {0, 1, 2, 1, 3, 2, 2, 3, 4};
  lp::Properties p("mesh");
  auto mesh = std::make_shared<lp::MeshShape>(p, m, "mesh");
  const lptest::ShapeUnderTest s(mesh);
  expectChi2(s, Point3(0.4f, 0.6f, 1.5f), 1, "mesh, from above");
  expectChi2(s, Point3(1.6f, 2.0f, 0.5f), 2, "mesh, from the side");
}

TEST(ShapeDirectSampling, DiskIsSampledByArea) {
  // Anisotropic and tilted, seen from its front and, nearly edge on, from behind (sampleDirect
  // of a shape is two-sided; only the area emitter is one-sided).
  const Transform toWorld = Transform::translate(Vec3(0.1f, -0.2f, 0.3f)) * Transform::rotate(Vec3(1, 0, 0), 30.f) *
                            Transform::scale(Vec3(0.7f, 0.4f, 1.f));
  const lptest::ShapeUnderTest s(makeShape("disk", toWorld));
  expectChi2(s, Point3(0.3f, -0.5f, 1.2f), 3, "disk, in front");
  expectChi2(s, Point3(-1.1f, 0.6f, 0.1f), 4, "disk, behind and nearly edge on");
}

TEST(ShapeDirectSampling, SphereSeenFromInsideIsSampledByArea) {
  const lptest::ShapeUnderTest s(makeShape("sphere", Transform::translate(Vec3(0.2f, 0.f, -0.1f)), 0.8f));
  expectChi2(s, Point3(0.25f, 0.05f, -0.1f), 5, "sphere, from near its centre");
  expectChi2(s, Point3(0.2f, 0.6f, 0.3f), 6, "sphere, from inside near its wall");
}

// Where on the cap the sphere's cone sampling puts its points. A direction at angle theta from
// the axis meets the sphere where the normal makes gamma with the way back to ref, with
// sin(gamma) = d sin(theta) / r, so u (1 - cos(theta) = u h, h = 1 - cos(theta_max)) follows from
// the point: u = (1 - cos^2 gamma)(2 - h) / (1 + sqrt(1 - h (1 - cos^2 gamma)(2 - h))), which
// must be uniform. The direction test above cannot see this: the directions were right when the
// points were not. The earlier code, which intersected a float direction with the sphere, fails
// it with chi2 239, 9.97e5 and 1.10e6 at radii 1e-2, 1e-4 and 1e-5 (most points pushed onto the
// silhouette, which bdpt's weights depend on; tests/regression/stress shows the image).
TEST(ShapeDirectSampling, SmallSphereConeSamplesAreUniformOverTheVisibleCap) {
  const Point3 centre(0.f, 2.f, 3.5f), ref(0.3f, 0.f, 1.7f);
  const glm::dvec3 toCentre = glm::dvec3(centre) - glm::dvec3(ref);
  const double dist2 = glm::dot(toCentre, toCentre);
  const int bins = 20;
  const int64_t n = 100000;
  const double threshold = [&] {  // p = 0.01 over the three radii (Sidak)
    boost::math::chi_squared dist(bins - 1);
    return boost::math::quantile(boost::math::complement(dist, 1.0 - std::pow(0.99, 1.0 / 3.0)));
  }();
  for (const float radius : {1e-2f, 1e-4f, 1e-5f}) {
    const lptest::ShapeUnderTest s(makeShape("sphere", Transform::translate(Vec3(centre)), radius));
    const double sin2Max = double(radius) * radius / dist2;
    const double h = sin2Max / (1.0 + std::sqrt(1.0 - sin2Max));
    lp::PCG32 rng(11, 1);
    std::vector<int64_t> counts(bins, 0);
    int64_t failed = 0;
    for (int64_t i = 0; i < n; ++i) {
      lp::PositionSample ps;
      float pdf = 0.f;
      if (!s.shape->sampleDirect(ref, lp::Point2(rng.nextFloat(), rng.nextFloat()), ps, pdf)) {
        ++failed;
        continue;
      }
      const glm::dvec3 back = glm::normalize(glm::dvec3(ref) - glm::dvec3(ps.p));
      const double cosGamma = glm::dot(glm::dvec3(ps.n), back);
      const double x = (1.0 - cosGamma * cosGamma) * (2.0 - h);
      const double u = x / (1.0 + std::sqrt(std::max(0.0, 1.0 - h * x)));
      ++counts[std::clamp(int(u * bins), 0, bins - 1)];
    }
    double chi2 = 0.0;
    const double expected = double(n - failed) / bins;
    for (int64_t c : counts) chi2 += (double(c) - expected) * (double(c) - expected) / expected;
    std::printf("  sphere of radius %g at distance %.2f: chi2 %.1f (dof %d, threshold %.1f), failed %lld\n",
                double(radius), std::sqrt(dist2), chi2, bins - 1, threshold, static_cast<long long>(failed));
    EXPECT_LT(chi2, threshold) << "radius " << radius;
    EXPECT_EQ(failed, 0) << "radius " << radius;
  }
}

}  // namespace
