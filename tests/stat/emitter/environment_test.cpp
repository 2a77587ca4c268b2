// constant and envmap: chi-square of direct and emitted-ray sampling, consistency, power,
// and envmap's lat-long orientation.
#include "emitter_helpers.h"
#include "core/emitter/sunsky/latlong_map.h"
#include "core/image/image.h"
#include "core/math/transform.h"

using namespace lp;
using namespace lptest;

namespace {

const Point3 kCenter(1, 2, 3);
constexpr float kRadius = 5.f;

TEST(Constant, SamplingConsistencyAndPower) {
  Properties p("constant");
  p.setColor("radiance", Spectrum(0.5f, 1.f, 2.f));
  auto sky = makeEmitter("constant", p, kCenter, kRadius);
  EXPECT_TRUE(sky->isInfinite());
  EXPECT_FALSE(sky->isDelta());
  expectChi2(directSampler(*sky, Point3(0.f)), emitterChi2Options(21, kSpotAndEnvironmentChi2Tests),
             "constant sampleDirect");
  expectChi2(raySampler(*sky, 4), emitterChi2Options(22, kSpotAndEnvironmentChi2Tests), "constant sampleRay");
  expectInfiniteDirectConsistent(*sky, kCenter, kRadius);
  expectInfiniteRaysConsistent(*sky, kCenter, kRadius);
  EXPECT_EQ(sky->evalEnvironment(glm::normalize(Vec3(1, 2, 3))), Spectrum(0.5f, 1.f, 2.f));
  // Radiance over 4 pi sr through the scene's cross-section pi R^2.
  EXPECT_NEAR(sky->power().z, 2.f * 4.f * Pi * Pi * kRadius * kRadius, 1e-2f);
}

// 64 x 32 lat-long map: a dim gradient with a bright spot (about 400 x brighter) around
// texel (19, 11).
std::string writeSpotMap() {
  const std::string path = scratchDir() + "/spot.exr";
  Image img(64, 32, 3);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      const float base = 0.05f + 0.1f * float(x) / 64.f + 0.05f * float(y) / 32.f;
      const float d2 = float((x - 19) * (x - 19) + (y - 11) * (y - 11));
      const float spot = 40.f * std::exp(-d2 / 3.f);
      img.at(x, y, 0) = base + spot;
      img.at(x, y, 1) = base + 0.5f * spot;
      img.at(x, y, 2) = base + 0.25f * spot + 0.02f;
    }
  writeEXR(path, img);
  return path;
}

Properties envmapProps(const std::string& path) {
  Properties p("envmap");
  p.setString("filename", path, SourceLocation{"/nowhere/scene.xml", 3, 5});
  return p;
}

TEST(Envmap, ChiSquareOfDirectAndRaySampling) {
  const std::string path = writeSpotMap();
  auto plain = makeEmitter("envmap", envmapProps(path), kCenter, kRadius);
  expectChi2(directSampler(*plain, Point3(0.f)), emitterChi2Options(31, kSpotAndEnvironmentChi2Tests),
             "envmap sampleDirect");
  expectChi2(raySampler(*plain, 5), emitterChi2Options(32, kSpotAndEnvironmentChi2Tests), "envmap sampleRay");

  Properties rotated = envmapProps(path);
  rotated.setTransform("toWorld", Transform::rotate(Vec3(1, 1, 0), 70.f));
  auto turned = makeEmitter("envmap", rotated, kCenter, kRadius);
  expectChi2(directSampler(*turned, Point3(3, -1, 2)), emitterChi2Options(33, kSpotAndEnvironmentChi2Tests),
             "rotated envmap sampleDirect");
  expectChi2(raySampler(*turned, 6), emitterChi2Options(34, kSpotAndEnvironmentChi2Tests), "rotated envmap sampleRay");
}

TEST(Envmap, SamplesAreConsistentWithEvalAndPdf) {
  Properties p = envmapProps(writeSpotMap());
  p.setFloat("scale", 3.f);
  p.setTransform("toWorld", Transform::rotate(Vec3(0, 0, 1), 30.f));
  auto env = makeEmitter("envmap", p, kCenter, kRadius);
  expectInfiniteDirectConsistent(*env, kCenter, kRadius);
  expectInfiniteRaysConsistent(*env, kCenter, kRadius);
}

TEST(Envmap, PowerIsTheRadianceIntegralTimesTheSceneDisk) {
  const std::string path = writeSpotMap();
  Properties p = envmapProps(path);
  p.setFloat("scale", 2.f);
  auto env = makeEmitter("envmap", p, kCenter, kRadius);
  // The texel sum, written independently: texel value * scale * its solid angle.
  const Image img = readImage(path);
  double texelSum = 0.0;
  for (int y = 0; y < img.height; ++y) {
    const double omega = (2.0 * Pi / img.width) * (std::cos(Pi * y / double(img.height)) -
                                                   std::cos(Pi * (y + 1) / double(img.height)));
    for (int x = 0; x < img.width; ++x) texelSum += 2.0 * img.at(x, y, 0) * omega;
  }
  const double area = Pi * kRadius * kRadius;
  EXPECT_NEAR(env->power().x, area * texelSum, 1e-5 * area * texelSum);
  // Quadrature of the bilinear radiance agrees with the texel sum up to the reconstruction's
  // smoothing (bilinear interpolation preserves the integral except for the sin(theta) weight
  // varying inside a texel, below 0.5% at 32 rows).
  Chi2Options opts;
  opts.initialSplits = 48;
  opts.integrationTolerance = 1e-6;
  const double quadrature = integrateOverSphere([&](const Vec3& d) { return double(env->evalEnvironment(d).x); }, opts);
  EXPECT_NEAR(quadrature, texelSum, 5e-3 * texelSum);
}

// 8 x 4 map: columns by quarters of u are red, green, blue, white; the lower half (rows 2, 3)
// is half as bright. Mitsuba's convention: d = (sin phi sin theta, cos theta, -cos phi sin theta)
// with phi = 2 pi u, theta = pi v.
std::string writeQuadrantMap() {
  const std::string path = scratchDir() + "/quadrants.exr";
  const Spectrum colours[4] = {Spectrum(1, 0, 0), Spectrum(0, 1, 0), Spectrum(0, 0, 1), Spectrum(1, 1, 1)};
  Image img(8, 4, 3);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = colours[x / 2][c] * (y < 2 ? 1.f : 0.5f) + 0.01f;
  writeEXR(path, img);
  return path;
}

TEST(Envmap, LatLongOrientationFollowsMitsuba) {
  auto env = makeEmitter("envmap", envmapProps(writeQuadrantMap()));
  const float h = std::sqrt(0.5f);
  // Directions at the centres of the quarter blocks (u = 1/8, 3/8, 5/8, 7/8; v = 1/4 or 3/4).
  EXPECT_TRUE(relativelyClose(env->evalEnvironment(Vec3(0.5f, h, -0.5f)), Spectrum(1.01f, 0.01f, 0.01f), 1e-5f));
  EXPECT_TRUE(relativelyClose(env->evalEnvironment(Vec3(0.5f, h, 0.5f)), Spectrum(0.01f, 1.01f, 0.01f), 1e-5f));
  EXPECT_TRUE(relativelyClose(env->evalEnvironment(Vec3(-0.5f, h, 0.5f)), Spectrum(0.01f, 0.01f, 1.01f), 1e-5f));
  EXPECT_TRUE(relativelyClose(env->evalEnvironment(Vec3(-0.5f, h, -0.5f)), Spectrum(1.01f), 1e-5f));
  EXPECT_TRUE(relativelyClose(env->evalEnvironment(Vec3(0.5f, -h, -0.5f)), Spectrum(0.51f, 0.01f, 0.01f), 1e-5f));
  // Straight up is the top row, straight down the bottom row (both averaged over all columns
  // at the pole only through bilinear blending of neighbouring columns, so check brightness).
  EXPECT_GT(luminance(env->evalEnvironment(Vec3(0, 1, 0))), luminance(env->evalEnvironment(Vec3(0, -1, 0))));

  // toWorld rotates the map: the red block moves to where the transform sends its direction.
  Properties p = envmapProps(writeQuadrantMap());
  const Transform rot = Transform::rotate(Vec3(0, 1, 0), 90.f);
  p.setTransform("toWorld", rot);
  auto turned = makeEmitter("envmap", p);
  const Vec3 redWorld = glm::normalize(rot.vector(Vec3(0.5f, h, -0.5f)));
  EXPECT_TRUE(relativelyClose(turned->evalEnvironment(redWorld), Spectrum(1.01f, 0.01f, 0.01f), 1e-5f));
}

TEST(Envmap, ABrightTexelLightsItsDirection) {
  // One bright texel at column 2, row 1 of a 16 x 8 map: u = 2.5/16, v = 1.5/8.
  const std::string path = scratchDir() + "/texel.exr";
  Image img(16, 8, 3);
  for (float& v : img.pixels) v = 1e-4f;
  for (int c = 0; c < 3; ++c) img.at(2, 1, c) = 1000.f;
  writeEXR(path, img);
  auto env = makeEmitter("envmap", envmapProps(path));
  const float phi = 2.f * Pi * 2.5f / 16.f, theta = Pi * 1.5f / 8.f;
  const Vec3 expected(std::sin(phi) * std::sin(theta), std::cos(theta), -std::cos(phi) * std::sin(theta));
  EXPECT_NEAR(env->evalEnvironment(expected).x, 1000.f, 1e-2f);
  EXPECT_TRUE(relativelyClose(LatLongMap::uvToDirection(Point2(2.5f / 16.f, 1.5f / 8.f)), expected, 1e-5f));
  // Importance sampling goes there: the mean sampled direction points at the texel.
  PCG32 rng(4, 4);
  Vec3 sum(0.f);
  for (int i = 0; i < 20000; ++i) {
    EmitterDirectSample ds;
    env->sampleDirect(Point3(0.f), Point2(rng.nextFloat(), rng.nextFloat()), ds);
    sum += ds.d;
  }
  EXPECT_GT(glm::dot(glm::normalize(sum), expected), 0.97f) << str(glm::normalize(sum)) << " vs " << str(expected);
}

TEST(Envmap, FileErrorsAreLoadErrorsAtTheFilename) {
  for (const std::string& path : {scratchDir() + "/missing.exr"}) {
    try {
      makeEmitter("envmap", envmapProps(path));
      ADD_FAILURE() << "must not load";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.where().line, 3) << e.describe();
    }
  }
  const std::string black = scratchDir() + "/black.exr";
  writeEXR(black, Image(8, 4, 3));
  try {
    makeEmitter("envmap", envmapProps(black));
    ADD_FAILURE() << "a black map must be refused";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 3) << e.describe();
  }
}

}  // namespace
