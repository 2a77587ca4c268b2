// spot and directional: profiles, emitted-ray sampling, weights, positions, power.
#include "emitter_helpers.h"
#include "core/math/transform.h"

using namespace lp;
using namespace lptest;

namespace {

constexpr float Deg = Pi / 180.f;

// Intensity leaving the spot at `pos` towards world direction w (from sampleDirect at unit distance).
Spectrum spotIntensity(const Emitter& e, const Point3& pos, const Vec3& w) {
  EmitterDirectSample ds;
  return e.sampleDirect(pos + w, Point2(0.5f), ds);
}

TEST(Spot, MitsubaLinearFalloff) {
  Properties p("spot");
  p.setColor("intensity", Spectrum(4.f, 8.f, 12.f));
  auto spot = makeEmitter("spot", p);  // cutoff 20, beam 15, at the origin along +Z
  auto along = [](float deg) { return Vec3(std::sin(deg * Deg), 0.f, std::cos(deg * Deg)); };
  EXPECT_NEAR(spotIntensity(*spot, Point3(0.f), along(0)).y, 8.f, 1e-5f);
  EXPECT_NEAR(spotIntensity(*spot, Point3(0.f), along(14.9f)).x, 4.f, 1e-5f);
  EXPECT_NEAR(spotIntensity(*spot, Point3(0.f), along(17.5f)).z, 6.f, 1e-3f);  // halfway down the ramp
  EXPECT_NEAR(spotIntensity(*spot, Point3(0.f), along(19.f)).x, 4.f * 0.2f, 1e-3f);
  EXPECT_EQ(spotIntensity(*spot, Point3(0.f), along(20.5f)).x, 0.f);
  EXPECT_EQ(spotIntensity(*spot, Point3(0.f), Vec3(0, 0, -1)).x, 0.f);
  // Inverse-square law and the delta flags.
  EmitterDirectSample ds;
  EXPECT_NEAR(spot->sampleDirect(Point3(0, 0, 3), Point2(0.1f), ds).y, 8.f / 9.f, 1e-5f);
  EXPECT_TRUE(ds.delta);
  EXPECT_FLOAT_EQ(ds.dist, 3.f);
  EXPECT_NEAR(ds.d.z, -1.f, 1e-6f);
  EXPECT_EQ(spot->pdfDirect(Point3(0, 0, 3), ds), 0.f);
  EXPECT_TRUE(spot->isDelta());
  EXPECT_FALSE(spot->isInfinite());
}

TEST(Spot, PositionAndTargetOrToWorld) {
  Properties p("spot");
  p.setPoint("position", Point3(1, 2, 3));
  p.setPoint("target", Point3(1, 4, 3));
  p.setFloat("cutoffAngle", 30.f);
  auto spot = makeEmitter("spot", p);
  EXPECT_NEAR(spotIntensity(*spot, Point3(1, 2, 3), Vec3(0, 1, 0)).x, 1.f, 1e-5f);
  EXPECT_EQ(spotIntensity(*spot, Point3(1, 2, 3), Vec3(0, 0, 1)).x, 0.f);
  // beamWidth defaults to 3/4 of the cutoff: full intensity at 22 degrees, ramp beyond 22.5.
  EXPECT_NEAR(spotIntensity(*spot, Point3(1, 2, 3), Vec3(std::sin(22 * Deg), std::cos(22 * Deg), 0)).x, 1.f, 1e-5f);
  EXPECT_NEAR(spotIntensity(*spot, Point3(1, 2, 3), Vec3(0, std::cos(26.25f * Deg), std::sin(26.25f * Deg))).x, 0.5f,
              1e-3f);

  Properties q("spot");
  q.setTransform("toWorld", Transform::lookAt(Point3(-1, 0, 0), Point3(-3, 0, 0), Vec3(0, 1, 0)));
  auto looking = makeEmitter("spot", q);
  EXPECT_NEAR(spotIntensity(*looking, Point3(-1, 0, 0), Vec3(-1, 0, 0)).x, 1.f, 1e-5f);
  EXPECT_EQ(spotIntensity(*looking, Point3(-1, 0, 0), Vec3(1, 0, 0)).x, 0.f);
}

TEST(Spot, EmittedRaysChiSquareAndWeights) {
  Properties p("spot");
  p.setColor("intensity", Spectrum(2.f));
  p.setFloat("cutoffAngle", 35.f);
  p.setFloat("beamWidth", 10.f);
  p.setTransform("toWorld", Transform::lookAt(Point3(0.5f, 0, 1), Point3(1.5f, 1, 0), Vec3(0, 0, 1)));
  auto spot = makeEmitter("spot", p);
  expectChi2(raySampler(*spot, 3), emitterChi2Options(11, kSpotAndEnvironmentChi2Tests), "spot sampleRay");

  PCG32 rng(1, 2);
  for (int i = 0; i < 20000; ++i) {
    EmitterRaySample rs;
    const Spectrum w = spot->sampleRay(Point2(rng.nextFloat(), rng.nextFloat()),
                                       Point2(rng.nextFloat(), rng.nextFloat()), rs);
    ASSERT_EQ(rs.pdfPos, 1.f);
    ASSERT_NEAR(glm::length(rs.ray.o - Point3(0.5f, 0, 1)), 0.f, 1e-6f);
    float pdfPos = 0.f, pdfDir = 0.f;
    spot->pdfRay(rs.ray.o, rs.n, rs.ray.d, pdfPos, pdfDir);
    ASSERT_EQ(pdfPos, 1.f);
    ASSERT_TRUE(relativelyClose(pdfDir, rs.pdfDir, 1e-5f));
    // Le * cos / (pdfPos * pdfDir) with Le the intensity (no cosine at a point).
    const Spectrum expected = spotIntensity(*spot, rs.ray.o, rs.ray.d) / rs.pdfDir;
    // Relative 1e-4, plus what float round-off in the angle (5e-7 rad, from re-deriving the
    // direction and acos near 35 degrees) does on the ramp, whose slope is I / (cutoff - beam).
    const float rampSlack = 5e-7f * 2.f / ((35.f - 10.f) * Deg) / rs.pdfDir;
    ASSERT_NEAR(w.x, expected.x, 1e-4f * expected.x + rampSlack) << str(w) << " vs " << str(expected);
  }
}

TEST(Spot, PowerIsTheIntegratedIntensity) {
  for (float beam : {10.f, 30.f, 35.f}) {
    Properties p("spot");
    p.setColor("intensity", Spectrum(1.f, 2.f, 3.f));
    p.setFloat("cutoffAngle", 35.f);
    p.setFloat("beamWidth", beam);
    auto spot = makeEmitter("spot", p);
    Chi2Options opts;
    opts.initialSplits = 32;
    const double integral =
        integrateOverSphere([&](const Vec3& w) { return double(spotIntensity(*spot, Point3(0.f), w).y); }, opts);
    EXPECT_NEAR(spot->power().y, integral, 1e-3 * integral) << "beamWidth " << beam;
    EXPECT_NEAR(spot->power().z / spot->power().x, 3.f, 1e-5f);
  }
}

TEST(Spot, RejectsBadAngles) {
  Properties p("spot");
  p.setFloat("cutoffAngle", 20.f);
  p.setFloat("beamWidth", 25.f);
  EXPECT_THROW(makeEmitter("spot", p), LoadError);
}

TEST(Directional, DirectSamplesAreTheIrradiance) {
  Properties p("directional");
  p.setColor("irradiance", Spectrum(3.f, 2.f, 1.f));
  p.setVector("direction", Vec3(0, -2, 0));
  auto sun = makeEmitter("directional", p);
  EmitterDirectSample ds;
  const Spectrum v = sun->sampleDirect(Point3(4, 0, 0), Point2(0.3f, 0.9f), ds);
  EXPECT_EQ(v, Spectrum(3.f, 2.f, 1.f));
  EXPECT_NEAR(ds.d.y, 1.f, 1e-6f);
  EXPECT_TRUE(ds.delta);
  EXPECT_FALSE(std::isfinite(ds.dist));
  EXPECT_EQ(sun->pdfDirect(Point3(4, 0, 0), ds), 0.f);
  EXPECT_TRUE(sun->isDelta());
  EXPECT_TRUE(sun->isInfinite());

  // toWorld rotates the local +Z travel direction: rotating +Z by 90 degrees about +X gives -Y.
  Properties q("directional");
  q.setTransform("toWorld", Transform::rotate(Vec3(1, 0, 0), 90.f));
  auto rotated = makeEmitter("directional", q);
  rotated->sampleDirect(Point3(0.f), Point2(0.5f), ds);
  EXPECT_NEAR(ds.d.y, 1.f, 1e-5f);
}

TEST(Directional, RaysLeaveAUniformDiskOfTheSceneRadius) {
  const Point3 center(1, 2, 3);
  const float radius = 5.f;
  const Vec3 dir = glm::normalize(Vec3(1, -2, 0.5f));
  Properties p("directional");
  p.setColor("irradiance", Spectrum(2.f));
  p.setVector("direction", dir);
  auto sun = makeEmitter("directional", p, center, radius);

  PCG32 rng(3, 4);
  const int n = 100000;
  double sumR2 = 0.0;
  int quadrant[4] = {0, 0, 0, 0};
  Vec3 s, t;
  coordinateSystem(dir, s, t);
  for (int i = 0; i < n; ++i) {
    EmitterRaySample rs;
    const Spectrum w = sun->sampleRay(Point2(rng.nextFloat(), rng.nextFloat()), Point2(rng.nextFloat(), 0.5f), rs);
    ASSERT_NEAR(glm::length(rs.ray.d - dir), 0.f, 1e-5f);
    // pdfPos is uniform on the disk of area pi R^2; the weight is E / pdfPos.
    ASSERT_NEAR(rs.pdfPos, 1.f / (Pi * radius * radius), 1e-9f);
    ASSERT_EQ(rs.pdfDir, 1.f);
    ASSERT_NEAR(w.x, 2.f * Pi * radius * radius, 1e-3f);
    float pdfPos = 0.f, pdfDir = 0.f;
    sun->pdfRay(rs.ray.o, rs.n, rs.ray.d, pdfPos, pdfDir);
    ASSERT_EQ(pdfPos, rs.pdfPos);
    // The disk is perpendicular to the light, a radius upstream of the centre.
    const Vec3 offset = rs.ray.o - (center - radius * dir);
    ASSERT_NEAR(glm::dot(offset, dir), 0.f, 1e-4f);
    const float r2 = glm::dot(offset, offset) / (radius * radius);
    ASSERT_LE(r2, 1.f + 1e-5f);
    sumR2 += r2;
    quadrant[(glm::dot(offset, s) > 0 ? 1 : 0) + (glm::dot(offset, t) > 0 ? 2 : 0)]++;
  }
  // Uniform on the unit disk: r^2 is uniform on [0,1] (mean 1/2, standard deviation 1/sqrt(12)).
  const double stdErr = std::sqrt(1.0 / 12.0 / n);
  EXPECT_NEAR(sumR2 / n, 0.5, 4.0 * stdErr);
  // Each quadrant holds a quarter (binomial standard deviation sqrt(n * 3/16)).
  for (int q = 0; q < 4; ++q) EXPECT_NEAR(quadrant[q], n / 4.0, 4.0 * std::sqrt(n * 3.0 / 16.0));
  EXPECT_NEAR(sun->power().x, 2.f * Pi * radius * radius, 1e-3f);
}

}  // namespace
