// The perspective camera: every fovAxis (and focalLength) gives the tangents its definition
// asks for, camera-space +x is the image's left, the importance We and the direction density
// integrate to one over the film, and near/far clipping bounds rays and connections.
#include "core/error.h"
#include "core/plugin/plugin.h"
#include "core/sensor/sensor.h"
#include <cmath>
#include <gtest/gtest.h>

namespace {

using lp::Point2;
using lp::Point3;
using lp::Vec3;

constexpr double Deg = M_PI / 180.0;

std::shared_ptr<lp::Sensor> makeCamera(int w, int h, lp::Properties p) {
  lp::Properties fp("hdrfilm");
  fp.setInt("width", w);
  fp.setInt("height", h);
  p.addChild(lp::PluginRegistry::instance().create(lp::ObjectKind::Film, "hdrfilm", fp));
  return std::dynamic_pointer_cast<lp::Sensor>(lp::PluginRegistry::instance().create(lp::ObjectKind::Sensor, "perspective", p));
}

std::shared_ptr<lp::Sensor> makeCamera(int w, int h, double fov, const std::string& axis) {
  lp::Properties p("perspective");
  p.setFloat("fov", fov);
  p.setString("fovAxis", axis);
  return makeCamera(w, h, p);
}

// Half-extent tangents of the frame, measured two ways: from sampleRay() at the film corner
// (0, 0), and from where sampleDirect() puts a point at a known camera-space direction.
struct Tangents {
  double x, y;
};

Tangents tangentsFromCorner(const lp::Sensor& cam) {
  lp::Ray ray;
  cam.sampleRay(Point2(0.f, 0.f), Point2(0.5f), ray);
  return {ray.d.x / ray.d.z, ray.d.y / ray.d.z};
}

// A point at camera-space (a, b, 1) (identity toWorld) lands at raster
// x = W/2 (1 - a / tanX), y = H/2 (1 - b / tanY); solve for the tangents.
Tangents tangentsFromProjection(const lp::Sensor& cam) {
  const lp::Vec2i size = cam.film().size();
  lp::SensorDirectSample ds;
  const float a = 0.1f, b = 0.05f;
  EXPECT_GT(cam.sampleDirect(Point3(a * 3.f, b * 3.f, 3.f), Point2(0.5f), ds).x, 0.f);
  return {a / (1.0 - 2.0 * ds.raster.x / size.x), b / (1.0 - 2.0 * ds.raster.y / size.y)};
}

void expectTangents(const lp::Sensor& cam, double tx, double ty, const std::string& what) {
  const Tangents c = tangentsFromCorner(cam), p = tangentsFromProjection(cam);
  EXPECT_NEAR(c.x, tx, 1e-5 * tx) << what;
  EXPECT_NEAR(c.y, ty, 1e-5 * ty) << what;
  EXPECT_NEAR(p.x, tx, 1e-4 * tx) << what;
  EXPECT_NEAR(p.y, ty, 1e-4 * ty) << what;
}

TEST(Perspective, FovAxisGivesTheExpectedTangents) {
  const double t = std::tan(0.5 * 50.0 * Deg);
  // Landscape 40x20 (aspect 2).
  expectTangents(*makeCamera(40, 20, 50.0, "x"), t, t / 2, "x");
  expectTangents(*makeCamera(40, 20, 50.0, "y"), 2 * t, t, "y");
  expectTangents(*makeCamera(40, 20, 50.0, "diagonal"), t * 2 / std::sqrt(5.0), t / std::sqrt(5.0), "diagonal");
  expectTangents(*makeCamera(40, 20, 50.0, "smaller"), 2 * t, t, "smaller (landscape: y)");
  expectTangents(*makeCamera(40, 20, 50.0, "larger"), t, t / 2, "larger (landscape: x)");
  // Portrait 20x40 (aspect 1/2): smaller is x, larger is y.
  expectTangents(*makeCamera(20, 40, 50.0, "smaller"), t, 2 * t, "smaller (portrait: x)");
  expectTangents(*makeCamera(20, 40, 50.0, "larger"), t / 2, t, "larger (portrait: y)");
}

TEST(Perspective, FocalLengthSpansTheDiagonalOfA35mmFrame) {
  lp::Properties p("perspective");
  p.setString("focalLength", "35mm");
  auto cam = makeCamera(30, 20, p);
  // Half diagonal of 36 x 24 mm over the focal length is the diagonal half-tangent.
  const double tDiag = std::sqrt(36.0 * 36.0 + 24.0 * 24.0) / 2.0 / 35.0;
  const double diag = std::sqrt(1.5 * 1.5 + 1.0);
  expectTangents(*cam, tDiag * 1.5 / diag, tDiag / diag, "35mm");
  // The default is 50mm.
  auto def = makeCamera(30, 20, lp::Properties("perspective"));
  const double tDef = std::sqrt(36.0 * 36.0 + 24.0 * 24.0) / 2.0 / 50.0;
  expectTangents(*def, tDef * 1.5 / diag, tDef / diag, "default 50mm");
}

TEST(Perspective, CameraPlusXIsTheImageLeft) {
  auto cam = makeCamera(64, 48, 60.0, "x");
  lp::SensorDirectSample ds;
  ASSERT_GT(cam->sampleDirect(Point3(0.5f, 0.f, 2.f), Point2(0.5f), ds).x, 0.f);
  EXPECT_LT(ds.raster.x, 32.f);
  EXPECT_NEAR(ds.raster.y, 24.f, 1e-3f);
  ASSERT_GT(cam->sampleDirect(Point3(0.f, 0.5f, 2.f), Point2(0.5f), ds).x, 0.f);
  EXPECT_LT(ds.raster.y, 24.f);  // +y is up: the top rows
  // Looking from +z towards the origin with y up, world +x is on the right of the picture.
  lp::Properties p("perspective");
  p.setFloat("fov", 60.0);
  p.setTransform("toWorld", lp::Transform::lookAt(Point3(0, 0, 5), Point3(0, 0, 0), Vec3(0, 1, 0)));
  auto looking = makeCamera(64, 48, p);
  ASSERT_GT(looking->sampleDirect(Point3(1, 0, 0), Point2(0.5f), ds).x, 0.f);
  EXPECT_GT(ds.raster.x, 32.f);
  ASSERT_GT(looking->sampleDirect(Point3(-1, 0, 0), Point2(0.5f), ds).x, 0.f);
  EXPECT_LT(ds.raster.x, 32.f);
}

// Midpoint rule over the forward hemisphere in (z, phi), where d(omega) = dz dphi.
template <class F>
double integrateForwardHemisphere(F f, int nz = 2000, int nphi = 4000) {
  double sum = 0.0;
  for (int i = 0; i < nz; ++i) {
    const double z = (i + 0.5) / nz, s = std::sqrt(1.0 - z * z);
    for (int j = 0; j < nphi; ++j) {
      const double phi = 2.0 * M_PI * (j + 0.5) / nphi;
      sum += f(Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(z)));
    }
  }
  return sum * (1.0 / nz) * (2.0 * M_PI / nphi);
}

TEST(Perspective, ImportanceAndDirectionDensityIntegrateToOneOverTheFilm) {
  auto cam = makeCamera(40, 30, 70.0, "x");
  const double tx = std::tan(35.0 * Deg), ty = tx * 30.0 / 40.0, area = 4.0 * tx * ty;
  // Integral of We cos over the frustum (Veach 1997, sec. 8.1.1: a pinhole's importance is
  // normalised so that it is one), and of the sampleRay() direction density.
  const double weIntegral = integrateForwardHemisphere([&](const Vec3& d) {
    lp::Ray ray{Point3(0.f), d, 0.f, 1e30f};
    return double(cam->evalWe(ray, nullptr).x) * d.z;
  });
  const double pdfIntegral = integrateForwardHemisphere([&](const Vec3& d) {
    float pdfPos, pdfDir;
    cam->pdfWe(lp::Ray{Point3(0.f), d, 0.f, 1e30f}, pdfPos, pdfDir);
    return double(pdfDir);
  });
  std::printf("  integral of We cos: %.5f, of pdfDir: %.5f\n", weIntegral, pdfIntegral);
  EXPECT_NEAR(weIntegral, 1.0, 1e-3);
  EXPECT_NEAR(pdfIntegral, 1.0, 1e-3);
  // The pinhole formulas at a few directions, and sampleDirect = We cos / d^2 at the same point.
  for (const Vec3& local : {Vec3(0, 0, 1), Vec3(0.3f, -0.2f, 1), Vec3(-0.6f, 0.5f, 1)}) {
    const Vec3 d = glm::normalize(local);
    const double c = d.z;
    Point2 raster;
    lp::Ray ray{Point3(0.f), d, 0.f, 1e30f};
    EXPECT_NEAR(cam->evalWe(ray, &raster).x, 1.0 / (area * c * c * c * c), 1e-5 / area / (c * c * c * c));
    float pdfPos, pdfDir;
    cam->pdfWe(ray, pdfPos, pdfDir);
    EXPECT_EQ(pdfPos, 1.f);
    EXPECT_NEAR(pdfDir, 1.0 / (area * c * c * c), 1e-5 / area / (c * c * c));
    lp::SensorDirectSample ds;
    const float dist = 2.5f;
    const lp::Spectrum v = cam->sampleDirect(Point3(dist * d), Point2(0.5f), ds);
    EXPECT_NEAR(v.x, 1.0 / (area * c * c * c * c) * c / (dist * dist), 1e-5 * v.x);
    EXPECT_TRUE(ds.delta);
    EXPECT_NEAR(ds.raster.x, raster.x, 1e-3f);
    EXPECT_NEAR(ds.raster.y, raster.y, 1e-3f);
    // And the ray through that raster position points back at the point.
    lp::Ray back;
    cam->sampleRay(raster, Point2(0.5f), back);
    EXPECT_NEAR(glm::dot(back.d, d), 1.f, 1e-6f);
  }
  // Outside the frame: nothing.
  lp::Ray outside{Point3(0.f), glm::normalize(Vec3(0.9f, 0, 1)), 0.f, 1e30f};
  EXPECT_EQ(cam->evalWe(outside, nullptr).x, 0.f);
}

TEST(Perspective, NearAndFarClip) {
  lp::Properties p("perspective");
  p.setFloat("fov", 60.0);
  p.setFloat("nearClip", 0.5);
  p.setFloat("farClip", 7.0);
  auto cam = makeCamera(20, 20, p);
  lp::Ray ray;
  cam->sampleRay(Point2(10.f, 10.f), Point2(0.5f), ray);
  EXPECT_NEAR(ray.tMin, 0.5f, 1e-6f);
  EXPECT_NEAR(ray.tMax, 7.f, 1e-5f);
  // At the corner the clip planes are farther along the ray, by 1 / cos.
  cam->sampleRay(Point2(0.f, 0.f), Point2(0.5f), ray);
  const float invCos = 1.f / ray.d.z;
  EXPECT_NEAR(ray.tMin, 0.5f * invCos, 1e-5f);
  EXPECT_NEAR(ray.tMax, 7.f * invCos, 1e-4f);
  lp::SensorDirectSample ds;
  EXPECT_EQ(cam->sampleDirect(Point3(0, 0, 0.4f), Point2(0.5f), ds).x, 0.f);
  EXPECT_GT(cam->sampleDirect(Point3(0, 0, 0.6f), Point2(0.5f), ds).x, 0.f);
  EXPECT_GT(cam->sampleDirect(Point3(0, 0, 6.9f), Point2(0.5f), ds).x, 0.f);
  EXPECT_EQ(cam->sampleDirect(Point3(0, 0, 7.1f), Point2(0.5f), ds).x, 0.f);
  lp::Properties bad("perspective");
  bad.setFloat("nearClip", 2.0);
  bad.setFloat("farClip", 1.0);
  EXPECT_THROW(makeCamera(8, 8, bad), lp::LoadError);
}

}  // namespace
