// The area emitter on a rectangle (a triangle mesh) and a sphere (analytic, sampled by its
// visible cone): sampleDirect() directions against pdfDirect() at the first surface point
// along each direction, value = radiance / pdf, emitted rays cosine-distributed about the
// normal with weight Le cos / (pdfPos pdfDir), power = pi A L.
#include "emitter_helpers.h"
#include "core/math/frame.h"
#include <gtest/gtest.h>
#include <limits>

using namespace lp;
using namespace lptest;

namespace {

// Nearest hit of a ray with a triangle mesh (Moller and Trumbore, "Fast, Minimum Storage
// Ray/Triangle Intersection", JGT 2(1), 1997); returns false on a miss.
bool intersectMesh(const TriangleMesh& mesh, const Point3& o, const Vec3& d, float& tHit) {
  tHit = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < mesh.triangleCount(); ++i) {
    const Point3 a = mesh.positions[mesh.indices[3 * i]], b = mesh.positions[mesh.indices[3 * i + 1]],
                 c = mesh.positions[mesh.indices[3 * i + 2]];
    const Vec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) continue;
    const Vec3 s = o - a;
    const float u = glm::dot(s, p) / det;
    if (u < 0.f || u > 1.f) continue;
    const Vec3 q = glm::cross(s, e1);
    const float v = glm::dot(d, q) / det;
    if (v < 0.f || u + v > 1.f) continue;
    const float t = glm::dot(e2, q) / det;
    if (t > 0.f && t < tHit) tHit = t;
  }
  return std::isfinite(tHit);
}

// The surface point (and its normal) first seen from ref along dir; false when none.
bool firstSurfacePoint(const Shape& shape, const Point3& ref, const Vec3& dir, Point3& p, Normal3& n) {
  float t;
  if (shape.geometry() == Shape::Geometry::Triangles) {
    if (!intersectMesh(*shape.mesh(), ref, dir, t)) return false;
    PositionSample any;
    shape.samplePosition(Point2(0.5f), any);  // a flat shape: one normal everywhere
    n = any.n;
  } else {
    Point2 uv;
    if (!shape.intersect(Ray{ref, dir, 0.f, Infinity}, t, uv)) return false;
    SurfaceInteraction si;
    shape.fillInteraction(Ray{ref, dir, 0.f, Infinity}, t, 0, uv, si);
    n = si.ng;
  }
  p = ref + t * dir;
  return true;
}

DirectionSampler areaDirectSampler(const Shape& shape, const Point3& ref) {
  const Emitter& e = *shape.emitter();
  DirectionSampler s;
  s.sample = [&e, ref](const Point2& u, float, Vec3& dir, bool& isDelta) {
    EmitterDirectSample ds;
    if (isBlack(e.sampleDirect(ref, u, ds))) return false;
    dir = ds.d;
    isDelta = ds.delta;
    return true;
  };
  s.pdf = [&e, &shape, ref](const Vec3& dir) {
    EmitterDirectSample ds;
    if (!firstSurfacePoint(shape, ref, dir, ds.p, ds.n)) return 0.0;
    ds.d = dir;
    ds.dist = glm::length(ds.p - ref);
    return double(e.pdfDirect(ref, ds));
  };
  return s;
}

// Emitted-ray directions in the local frame of the normal at their origin, against pdfRay()
// for that normal: every area light must emit a cosine lobe about its normal.
DirectionSampler areaLocalRaySampler(const Emitter& e, uint64_t seed) {
  auto rng = std::make_shared<PCG32>(seed, 17);
  DirectionSampler s;
  s.sample = [&e, rng](const Point2& u, float, Vec3& dir, bool& isDelta) {
    EmitterRaySample rs;
    if (isBlack(e.sampleRay(Point2(rng->nextFloat(), rng->nextFloat()), u, rs))) return false;
    dir = Frame(rs.n).toLocal(rs.ray.d);
    isDelta = false;
    return true;
  };
  s.pdf = [&e](const Vec3& local) {
    float pdfPos, pdfDir;
    e.pdfRay(Point3(0.f), Normal3(0, 0, 1), local, pdfPos, pdfDir);
    return double(pdfDir);
  };
  return s;
}

// Emitted-ray directions of a flat emitter in world space, against pdfRay() for its one normal.
DirectionSampler flatWorldRaySampler(const Emitter& e, const Normal3& n, uint64_t seed) {
  auto rng = std::make_shared<PCG32>(seed, 19);
  DirectionSampler s;
  s.sample = [&e, rng](const Point2& u, float, Vec3& dir, bool& isDelta) {
    EmitterRaySample rs;
    if (isBlack(e.sampleRay(Point2(rng->nextFloat(), rng->nextFloat()), u, rs))) return false;
    dir = rs.ray.d;
    isDelta = false;
    return true;
  };
  s.pdf = [&e, n](const Vec3& dir) {
    float pdfPos, pdfDir;
    e.pdfRay(Point3(0.f), n, dir, pdfPos, pdfDir);
    return double(pdfDir);
  };
  return s;
}

// This file's chi-square options; a finer first split for the small, near rectangle.
Chi2Options areaChi2Options(uint64_t seed, int initialSplits = 8) {
  Chi2Options opts = emitterChi2Options(seed, kAreaAndPointChi2Tests);
  opts.initialSplits = initialSplits;
  return opts;
}

// Direct samples from ref: value = radiance / pdfDirect and ds.pdf = pdfDirect (relative 1e-4),
// on the emitter's front side; returns how many were checked.
int checkDirectWeights(const Shape& shape, const Point3& ref, const Spectrum& radiance) {
  const Emitter& e = *shape.emitter();
  PCG32 rng(11, 12);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    EmitterDirectSample ds;
    const Spectrum v = e.sampleDirect(ref, Point2(rng.nextFloat(), rng.nextFloat()), ds);
    if (isBlack(v)) continue;
    const float pdf = e.pdfDirect(ref, ds);
    std::string problem;
    if (!relativelyClose(ds.pdf, pdf, 1e-4)) problem = "pdf " + std::to_string(ds.pdf) + " vs pdfDirect " + std::to_string(pdf);
    else if (!relativelyClose(v, radiance / pdf, 1e-4)) problem = "value " + str(v) + " vs radiance / pdf " + str(radiance / pdf);
    else if (!(glm::dot(ds.n, ds.d) < 0.f)) problem = "sampled the back side";
    else if (ds.delta) problem = "delta flag set";
    else if (!relativelyClose(glm::length(ds.p - ref), ds.dist, 1e-4)) problem = "dist " + std::to_string(ds.dist);
    if (!problem.empty()) {
      ADD_FAILURE() << problem << " at d=" << str(ds.d);
      return checked;
    }
    ++checked;
  }
  return checked;
}

// Emitted rays: weight = Le cos / (pdfPos pdfDir), pdfRay reproduces both densities,
// pdfPos = 1 / area, and the direction leaves the front side.
void checkRayWeights(const Shape& shape, const Spectrum& radiance) {
  const Emitter& e = *shape.emitter();
  PCG32 rng(21, 22);
  for (int i = 0; i < 20000; ++i) {
    EmitterRaySample rs;
    const Spectrum w = e.sampleRay(Point2(rng.nextFloat(), rng.nextFloat()), Point2(rng.nextFloat(), rng.nextFloat()), rs);
    const float cosine = glm::dot(rs.n, rs.ray.d);
    ASSERT_GE(cosine, 0.f);
    if (!(rs.pdfDir > 0.f)) continue;
    float pdfPos, pdfDir;
    e.pdfRay(rs.ray.o, rs.n, rs.ray.d, pdfPos, pdfDir);
    ASSERT_TRUE(relativelyClose(pdfPos, rs.pdfPos, 1e-5)) << pdfPos << " vs " << rs.pdfPos;
    ASSERT_TRUE(relativelyClose(pdfDir, rs.pdfDir, 1e-4)) << pdfDir << " vs " << rs.pdfDir;
    ASSERT_TRUE(relativelyClose(rs.pdfPos, 1.0 / shape.area(), 1e-4));
    const Spectrum expected = radiance * cosine / (rs.pdfPos * rs.pdfDir);
    ASSERT_TRUE(relativelyClose(w, expected, 1e-4)) << str(w) << " vs " << str(expected);
  }
}

const Spectrum kRadiance(1.f, 2.f, 3.f);

Transform rectangleToWorld() {
  // A 1.2 x 0.8 rectangle at z = 0.4, tilted 30 degrees about x; its normal leans towards -y.
  return Transform::translate(Vec3(0.1f, -0.2f, 0.4f)) * Transform::rotate(Vec3(1, 0, 0), 30.f) *
         Transform::scale(Vec3(0.6f, 0.4f, 1.f));
}

TEST(AreaEmitter, RectangleDirectSamplingMatchesPdfDirect) {
  auto shape = makeLitShape("rectangle", rectangleToWorld(), kRadiance);
  ASSERT_TRUE(shape->emitter());
  PositionSample any;
  shape->samplePosition(Point2(0.5f), any);
  const Point3 front1 = Point3(0.1f, -0.2f, 0.4f) + 0.7f * any.n, front2 = Point3(0.9f, 0.4f, 0.4f) + 0.5f * any.n;
  expectChi2(areaDirectSampler(*shape, front1), areaChi2Options(1, 48), "rectangle sampleDirect, near and in front");
  expectChi2(areaDirectSampler(*shape, front2), areaChi2Options(2, 48), "rectangle sampleDirect, off to the side");
  EXPECT_GT(checkDirectWeights(*shape, front1, kRadiance), 19000);
  EXPECT_GT(checkDirectWeights(*shape, front2, kRadiance), 19000);
  // From behind: nothing (one-sided), and pdfDirect is zero there too.
  const Point3 behind = Point3(0.1f, -0.2f, 0.4f) - 0.7f * any.n;
  EmitterDirectSample ds;
  EXPECT_TRUE(isBlack(shape->emitter()->sampleDirect(behind, Point2(0.3f, 0.6f), ds)));
  EXPECT_EQ(shape->emitter()->pdfDirect(behind, ds), 0.f);
}

TEST(AreaEmitter, SphereDirectSamplingMatchesPdfDirect) {
  auto shape = makeLitShape("sphere", Transform::translate(Vec3(0.5f, 0.f, 0.f)), kRadiance, 0.8f);
  // The sphere spans many (cos theta, phi) cells when seen along the x axis.
  const Point3 near(-0.9f, 0.f, 0.1f), far(-3.f, 0.5f, -0.4f);
  expectChi2(areaDirectSampler(*shape, near), areaChi2Options(3), "sphere sampleDirect, near");
  expectChi2(areaDirectSampler(*shape, far), areaChi2Options(4), "sphere sampleDirect, far");
  EXPECT_GT(checkDirectWeights(*shape, near, kRadiance), 19000);
  EXPECT_GT(checkDirectWeights(*shape, far, kRadiance), 19000);
}

TEST(AreaEmitter, EmittedRaysAreCosineDistributedWithConsistentWeights) {
  auto rect = makeLitShape("rectangle", rectangleToWorld(), kRadiance);
  auto sphere = makeLitShape("sphere", Transform::translate(Vec3(0.5f, 0.f, 0.f)), kRadiance, 0.8f);
  PositionSample any;
  rect->samplePosition(Point2(0.5f), any);
  expectChi2(flatWorldRaySampler(*rect->emitter(), any.n, 5), areaChi2Options(5),
             "rectangle sampleRay (world frame, tilted normal)");
  expectChi2(areaLocalRaySampler(*sphere->emitter(), 6), areaChi2Options(6), "sphere sampleRay (local frame)");
  checkRayWeights(*rect, kRadiance);
  checkRayWeights(*sphere, kRadiance);
  // Power: pi * area * radiance.
  const Spectrum rectPower = rect->emitter()->power(), spherePower = sphere->emitter()->power();
  EXPECT_TRUE(relativelyClose(rectPower, kRadiance * float(M_PI * 1.2 * 0.8), 1e-4)) << str(rectPower);
  EXPECT_TRUE(relativelyClose(spherePower, kRadiance * float(M_PI * 4 * M_PI * 0.64), 1e-4)) << str(spherePower);
}

}  // namespace
