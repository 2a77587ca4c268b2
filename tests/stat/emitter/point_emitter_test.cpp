// The point emitter: inverse-square direct light with the delta flag, emitted rays uniform on
// the sphere with weight 4 pi I, power 4 pi I.
#include "emitter_helpers.h"
#include <gtest/gtest.h>

using namespace lp;
using namespace lptest;

namespace {

std::shared_ptr<Emitter> makePoint(const Point3& position, const Spectrum& intensity) {
  Properties p("point");
  p.setPoint("position", position);
  p.setColor("intensity", intensity);
  return std::dynamic_pointer_cast<Emitter>(PluginRegistry::instance().create(ObjectKind::Emitter, "point", p));
}

TEST(PointEmitter, DirectLightFallsOffWithTheSquaredDistance) {
  const Spectrum I(2.f, 4.f, 6.f);
  auto e = makePoint(Point3(1, 2, 3), I);
  EXPECT_TRUE(e->isDelta());
  for (const Point3& ref : {Point3(1, 2, 0), Point3(-1, 0.5f, 4), Point3(1.1f, 2, 3)}) {
    EmitterDirectSample ds;
    const Spectrum v = e->sampleDirect(ref, Point2(0.3f, 0.8f), ds);
    const Vec3 toLight = Point3(1, 2, 3) - ref;
    const float d2 = glm::dot(toLight, toLight);
    EXPECT_TRUE(relativelyClose(v, I / d2, 1e-5)) << str(v);
    EXPECT_TRUE(ds.delta);
    EXPECT_EQ(ds.pdf, 1.f);
    EXPECT_NEAR(ds.dist, std::sqrt(d2), 1e-5f);
    EXPECT_NEAR(glm::dot(ds.d, toLight / std::sqrt(d2)), 1.f, 1e-6f);
    EXPECT_EQ(e->pdfDirect(ref, ds), 0.f);
  }
  EXPECT_TRUE(relativelyClose(e->power(), I * float(4 * M_PI), 1e-6)) << str(e->power());
}

TEST(PointEmitter, EmittedRaysAreUniformOnTheSphere) {
  const Spectrum I(0.5f, 1.f, 2.f);
  auto e = makePoint(Point3(-1, 0, 2), I);
  DirectionSampler s;
  s.sample = [&](const Point2& u, float, Vec3& dir, bool& isDelta) {
    EmitterRaySample rs;
    if (isBlack(e->sampleRay(Point2(0.5f), u, rs))) return false;
    dir = rs.ray.d;
    isDelta = false;
    return true;
  };
  s.pdf = [&](const Vec3& dir) {
    float pdfPos, pdfDir;
    e->pdfRay(Point3(-1, 0, 2), Normal3(0.f), dir, pdfPos, pdfDir);
    return double(pdfDir);
  };
  const Chi2Result r = expectChi2(s, emitterChi2Options(7, kAreaAndPointChi2Tests), "point sampleRay");
  EXPECT_NEAR(r.pdfIntegral, 1.0, 1e-4);  // a uniform density integrates almost exactly

  PCG32 rng(1, 2);
  for (int i = 0; i < 10000; ++i) {
    EmitterRaySample rs;
    const Spectrum w = e->sampleRay(Point2(rng.nextFloat(), rng.nextFloat()), Point2(rng.nextFloat(), rng.nextFloat()), rs);
    ASSERT_EQ(rs.ray.o, Point3(-1, 0, 2));
    ASSERT_EQ(rs.pdfPos, 1.f);
    ASSERT_NEAR(rs.pdfDir, 1.0 / (4 * M_PI), 1e-7);
    ASSERT_NEAR(glm::length(rs.ray.d), 1.f, 1e-5f);
    // I / (pdfPos pdfDir) with no cosine at a point.
    ASSERT_TRUE(relativelyClose(w, I * float(4 * M_PI), 1e-5)) << str(w);
  }
}

}  // namespace
