// Emitters other than `area` (which the furnace covers) end to end against closed forms, for
// every integrator of tests/common/integrators.h:
//  - a diffuse sphere of albedo a under a uniform sky of radiance L, from `constant` and from
//    `envmap` with a constant map: every point of the sphere reflects a L (it sees nothing but
//    sky, the cosine-weighted hemisphere integrates to one, and a convex body never sees
//    itself), and the camera sees nothing but the sphere;
//  - a diffuse plane under a `point` light of intensity I at height h: the radiance of a plane
//    point is (a / pi) I cos(theta) / r^2. The camera looks straight down, so each pixel sees an
//    axis-aligned rectangle of the plane, uniformly by area, and its exact value is
//    (a / pi) I Omega / A, Omega being the solid angle that the rectangle subtends at the light
//    (the integral of cos(theta) / r^2 over it) and A its area;
//  - the plane under a `spot` pointing straight down (Mitsuba 0.6's profile, docs/emitters.md:
//    full intensity up to beamWidth, linear in the angle down to zero at cutoffAngle): the same
//    closed form for pixels inside the full beam, a 64 x 64 midpoint quadrature for pixels on
//    the ramp, and exactly zero for pixels beyond the cutoff;
//  - the plane under a `directional` light of irradiance E arriving at the angle theta to the
//    normal: (a / pi) E cos(theta) everywhere.
// A single plane or a single convex sphere reflects no light twice, so these hold for any
// maxDepth; the integrators run unbounded.
//
// The judgement (Agreement): over a group of pixels, the ratio of the image's sum to the exact
// sum, and the standard error of that ratio from the spread of the per-pixel residuals
// (render - exact: the pixels are independent estimates, and subtracting the exact values takes
// the image's own structure out of the spread). A case passes when, in each channel, the ratio is
// within four standard errors of 1 over all lit pixels and over the brighter and the dimmer half
// of them (so that a wrong falloff cannot hide in the mean). The standard error over all lit
// pixels must stay under 0.25%, so the tolerance stays under 1% and a 2% error cannot pass; each
// case checks that its own render scaled by 1.02 fails.
//
// Measured (128 spp, seed 3): ratios 0.9985 to 1.0005 with standard errors 0.00004 (path, point)
// to 0.0017 (bdpt and pcbpt, spot); path under the directional light is exact. Broken variants
// tried: every light's intensity, irradiance or radiance (and the envmap's texels) times 1.02 in
// the scene text below failed all 15 cases, ratios 1.0185 (bdpt, sky) to 1.0205 (bdpt, point)
// with standard errors of at most 0.0018; the spot's beamWidth 27 instead of 25 failed all three
// integrators, ratio 1.054 +- 0.002 (dimmer half 1.155 +- 0.005).
#include "common/integrators.h"
#include "common/render.h"
#include "common/scratch.h"
#include "core/scene/scene.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <numeric>
#include <tuple>

namespace {

constexpr double Pi = 3.14159265358979323846;
constexpr int Size = 32;                        // the film is Size x Size pixels
constexpr double Albedo[3] = {0.8, 0.6, 0.4};  // of the sphere and of the plane
const char* const AlbedoXml = R"(<bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.6, 0.4"/></bsdf>)";

std::string sceneXml(const std::string& lookat, float fov, const std::string& content) {
  return R"(<scene version="0.6.0">
  <integrator type="path"/>
  <sensor type="perspective"><float name="fov" value=")" +
         std::to_string(fov) + R"("/>
    <transform name="toWorld">)" +
         lookat + R"(</transform>
    <sampler type="independent"><integer name="sampleCount" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value=")" +
         std::to_string(Size) + R"("/><integer name="height" value=")" + std::to_string(Size) + R"("/>
      <rfilter type="box"/></film>
  </sensor>
)" + content + "\n</scene>\n";
}

// ---- The sphere under a uniform sky -----------------------------------------------------------
// The unit sphere at the origin, seen from distance 3 with a 25 degree field of view: the frame's
// corners are 17.4 degrees off the axis, inside the sphere's 19.5 degree silhouette.
const double SkyRadiance[3] = {1.5, 1.0, 2.0};

std::string sphereUnderSky(const std::string& emitter) {
  return sceneXml(R"(<lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/>)", 25.f,
                  std::string(R"(<shape type="sphere"><float name="radius" value="1"/>)") + AlbedoXml + "</shape>\n" +
                      emitter);
}

// a L at every pixel, after checking that every pixel's corners see the sphere.
lp::Image sphereExact(const lp::Scene& scene) {
  lp::Image exact(Size, Size, 3);
  for (int y = 0; y <= Size; ++y)
    for (int x = 0; x <= Size; ++x) {
      lp::Ray ray;
      scene.sensor().sampleRay(lp::Point2(float(x), float(y)), lp::Point2(0.5f), ray);
      lp::SurfaceInteraction si;
      EXPECT_TRUE(scene.intersect(ray, si)) << "the corner " << x << "," << y << " of the film misses the sphere";
    }
  for (int y = 0; y < Size; ++y)
    for (int x = 0; x < Size; ++x)
      for (int c = 0; c < 3; ++c) exact.at(x, y, c) = float(Albedo[c] * SkyRadiance[c]);
  return exact;
}

// ---- The plane y = 0 seen from straight above -------------------------------------------------
// The camera 3 above the origin with a 28 degree field of view sees |x|, |z| <= 0.75; the
// plane's rectangle reaches 1.5.
std::string planeUnder(const std::string& emitter) {
  return sceneXml(R"(<lookat origin="0, 3, 0" target="0, 0, 0" up="0, 0, 1"/>)", 28.f,
                  std::string(R"(<shape type="rectangle"><transform name="toWorld"><scale value="1.5"/>)"
                              R"(<rotate x="1" angle="-90"/></transform>)") +
                      AlbedoXml + "</shape>\n" + emitter);
}

struct Rect {
  double x0, x1, z0, z1;
  double area() const { return (x1 - x0) * (z1 - z0); }
};

// The part of the plane that pixel (px, py) sees: the rectangle between the plane points of its
// corners (the film is parallel to the plane, so the pixel maps onto it by a similarity).
Rect footprint(const lp::Sensor& sensor, int px, int py) {
  std::array<std::array<double, 2>, 4> corners;
  for (int k = 0; k < 4; ++k) {
    lp::Ray ray;
    sensor.sampleRay(lp::Point2(float(px + (k & 1)), float(py + (k >> 1))), lp::Point2(0.5f), ray);
    const double t = -double(ray.o.y) / double(ray.d.y);
    corners[size_t(k)] = {ray.o.x + t * ray.d.x, ray.o.z + t * ray.d.z};
  }
  Rect r{1e30, -1e30, 1e30, -1e30};
  for (const auto& c : corners) {
    r.x0 = std::min(r.x0, c[0]), r.x1 = std::max(r.x1, c[0]);
    r.z0 = std::min(r.z0, c[1]), r.z1 = std::max(r.z1, c[1]);
  }
  // An axis-aligned rectangle: every corner lies on one x edge and one z edge.
  for (const auto& c : corners) {
    const bool onX = std::min(std::abs(c[0] - r.x0), std::abs(c[0] - r.x1)) < 1e-5;
    const bool onZ = std::min(std::abs(c[1] - r.z0), std::abs(c[1] - r.z1)) < 1e-5;
    EXPECT_TRUE(onX && onZ) << "pixel " << px << "," << py << " does not see an axis-aligned rectangle";
  }
  return r;
}

// The solid angle that r subtends at the point at height h above the plane point (lx, lz): the
// integral of cos(theta) / dist^2 over r. F(x, z) is that of [0, x] x [0, z] (odd in x and z).
double solidAngle(Rect r, double lx, double lz, double h) {
  auto F = [h](double x, double z) { return std::atan(x * z / (h * std::sqrt(x * x + z * z + h * h))); };
  r = {r.x0 - lx, r.x1 - lx, r.z0 - lz, r.z1 - lz};
  return F(r.x1, r.z1) - F(r.x0, r.z1) - F(r.x1, r.z0) + F(r.x0, r.z0);
}

// Every pixel: (a / pi) times the mean over its footprint of `irradiance(footprint)` / area.
lp::Image planeExact(const lp::Scene& scene, const std::function<std::array<double, 3>(const Rect&)>& meanIrradiance) {
  lp::Image exact(Size, Size, 3);
  for (int y = 0; y < Size; ++y)
    for (int x = 0; x < Size; ++x) {
      const std::array<double, 3> E = meanIrradiance(footprint(scene.sensor(), x, y));
      for (int c = 0; c < 3; ++c) exact.at(x, y, c) = float(Albedo[c] / Pi * E[size_t(c)]);
    }
  return exact;
}

// The point light, off the camera's axis.
constexpr double PointX = 0.3, PointZ = -0.2, PointHeight = 1.0;
const double PointIntensity[3] = {3.0, 2.0, 1.0};

// The spot straight down from 1 above (0.1, 0.05): the full beam (25 degrees) reaches 0.466 from
// its foot, the cutoff (40 degrees) 0.839; the frame's corners are 1 away, so the view has all
// three parts.
constexpr double SpotX = 0.1, SpotZ = 0.05, SpotHeight = 1.0, SpotBeam = 25.0, SpotCutoff = 40.0;
const double SpotIntensity[3] = {2.0, 3.0, 1.5};

double spotProfile(double theta) {
  const double b = SpotBeam * Pi / 180, c = SpotCutoff * Pi / 180;
  if (theta <= b) return 1.0;
  if (theta >= c) return 0.0;
  return (c - theta) / (c - b);
}

// The nearest and the farthest distance of r's points from the plane point (lx, lz).
std::pair<double, double> distanceRange(const Rect& r, double lx, double lz) {
  const double nx = std::max({r.x0 - lx, 0.0, lx - r.x1}), nz = std::max({r.z0 - lz, 0.0, lz - r.z1});
  const double fx = std::max(std::abs(r.x0 - lx), std::abs(r.x1 - lx)), fz = std::max(std::abs(r.z0 - lz), std::abs(r.z1 - lz));
  return {std::hypot(nx, nz), std::hypot(fx, fz)};
}

std::array<double, 3> spotMeanIrradiance(const Rect& r) {
  const auto [nearest, farthest] = distanceRange(r, SpotX, SpotZ);
  const double h = SpotHeight;
  double factor;  // the mean over r of profile(theta) cos(theta) / dist^2
  if (farthest <= h * std::tan(SpotBeam * Pi / 180)) {
    factor = solidAngle(r, SpotX, SpotZ, h) / r.area();
  } else if (nearest >= h * std::tan(SpotCutoff * Pi / 180)) {
    factor = 0.0;
  } else {
    constexpr int N = 64;
    double sum = 0.0;
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < N; ++i) {
        const double x = r.x0 + (i + 0.5) / N * (r.x1 - r.x0) - SpotX, z = r.z0 + (j + 0.5) / N * (r.z1 - r.z0) - SpotZ;
        const double rho = std::hypot(x, z), dist2 = rho * rho + h * h;
        sum += spotProfile(std::atan2(rho, h)) * (h / std::sqrt(dist2)) / dist2;
      }
    factor = sum / (N * N);
  }
  return {SpotIntensity[0] * factor, SpotIntensity[1] * factor, SpotIntensity[2] * factor};
}

// The directional light travels along (0.3, -1, 0.2): cos(theta) = 1 / |(0.3, -1, 0.2)|.
const double DirectionalIrradiance[3] = {1.0, 2.0, 3.0};

// ---- The cases ----------------------------------------------------------------------------------
struct LightCase {
  std::string name;
  std::function<std::string(const lptest::ScratchDir&)> xml;  // may write files that the scene reads
  std::function<lp::Image(const lp::Scene&)> exact;
};

std::ostream& operator<<(std::ostream& os, const LightCase& c) { return os << c.name; }

const std::vector<LightCase>& lightCases() {
  static const std::vector<LightCase> cases = {
      {"ConstantSkyOnASphere",
       [](const lptest::ScratchDir&) {
         return sphereUnderSky(R"(<emitter type="constant"><rgb name="radiance" value="1.5, 1.0, 2.0"/></emitter>)");
       },
       sphereExact},
      {"ConstantEnvmapOnASphere",
       [](const lptest::ScratchDir& dir) {
         lp::Image map(16, 8, 3);
         for (size_t i = 0; i < map.pixels.size(); ++i) map.pixels[i] = float(SkyRadiance[i % 3]);
         const std::string file = dir.file("constant-sky.exr");
         lp::writeEXR(file, map);
         return sphereUnderSky(R"(<emitter type="envmap"><string name="filename" value=")" + file + R"("/></emitter>)");
       },
       sphereExact},
      {"PointLightOnAPlane",
       [](const lptest::ScratchDir&) {
         return planeUnder(R"(<emitter type="point"><point name="position" x="0.3" y="1" z="-0.2"/>)"
                           R"(<rgb name="intensity" value="3, 2, 1"/></emitter>)");
       },
       [](const lp::Scene& scene) {
         return planeExact(scene, [](const Rect& r) {
           const double factor = solidAngle(r, PointX, PointZ, PointHeight) / r.area();
           return std::array<double, 3>{PointIntensity[0] * factor, PointIntensity[1] * factor, PointIntensity[2] * factor};
         });
       }},
      {"SpotLightOnAPlane",
       [](const lptest::ScratchDir&) {
         return planeUnder(R"(<emitter type="spot"><point name="position" x="0.1" y="1" z="0.05"/>)"
                           R"(<point name="target" x="0.1" y="0" z="0.05"/><rgb name="intensity" value="2, 3, 1.5"/>)"
                           R"(<float name="cutoffAngle" value="40"/><float name="beamWidth" value="25"/></emitter>)");
       },
       [](const lp::Scene& scene) { return planeExact(scene, spotMeanIrradiance); }},
      {"DirectionalLightOnAPlane",
       [](const lptest::ScratchDir&) {
         return planeUnder(R"(<emitter type="directional"><vector name="direction" x="0.3" y="-1" z="0.2"/>)"
                           R"(<rgb name="irradiance" value="1, 2, 3"/></emitter>)");
       },
       [](const lp::Scene& scene) {
         const double cosTheta = 1.0 / std::sqrt(0.3 * 0.3 + 1.0 + 0.2 * 0.2);
         return planeExact(scene, [cosTheta](const Rect&) {
           return std::array<double, 3>{DirectionalIrradiance[0] * cosTheta, DirectionalIrradiance[1] * cosTheta,
                                        DirectionalIrradiance[2] * cosTheta};
         });
       }},
  };
  return cases;
}

// ---- The judgement ------------------------------------------------------------------------------
struct Agreement {
  double ratio = 0, standardError = 0;
  // 1e-6: the float rounding of an exact render (path under the directional light: every camera
  // sample is its pixel's exact value, so the standard error is zero).
  bool within(double sigmas) const { return std::abs(ratio - 1.0) <= sigmas * standardError + 1e-6; }
};

// sum(scale * image) / sum(exact) over `pixels` in channel c, and the standard error of that ratio.
Agreement agreement(const lp::Image& img, const lp::Image& exact, int c, const std::vector<size_t>& pixels,
                    double scale = 1.0) {
  double sumExact = 0, sumImage = 0, sumResidual = 0, sumResidual2 = 0;
  for (size_t p : pixels) {
    const double v = scale * img.pixels[p * 3 + size_t(c)], e = exact.pixels[p * 3 + size_t(c)];
    sumExact += e;
    sumImage += v;
    sumResidual += v - e;
    sumResidual2 += (v - e) * (v - e);
  }
  const double n = double(pixels.size()), meanResidual = sumResidual / n;
  const double variance = std::max(0.0, (sumResidual2 / n - meanResidual * meanResidual) * n / (n - 1));
  return {sumImage / sumExact, std::sqrt(variance / n) / (sumExact / n)};
}

std::string describe(const Agreement& a) {
  return std::to_string(a.ratio) + " +- " + std::to_string(a.standardError);
}

using LightParam = std::tuple<lptest::IntegratorUnderTest, LightCase>;
class AnalyticLights : public ::testing::TestWithParam<LightParam> {};

TEST_P(AnalyticLights, EveryPixelAgreesWithTheClosedForm) {
  const auto& [integrator, c] = GetParam();
  lptest::ScratchDir dir("analytic-lights");
  const std::string file = dir.write("scene.xml", c.xml(dir));
  const std::shared_ptr<lp::Scene> scene = lp::buildScene(lp::parseSceneFile(file, {}));
  const lp::Image exact = c.exact(*scene);

  lptest::RenderRequest r;
  r.scene = file;
  r.integrator = integrator.name;
  r.params = integrator.params;
  r.spp = 128;
  r.seed = 3;
  const lp::Image img = lptest::renderImage(r);
  ASSERT_EQ(img.width, Size);
  ASSERT_EQ(img.height, Size);

  // Lit pixels sorted by their exact value (ties in pixel order); the rest must be black.
  std::vector<size_t> lit;
  for (size_t p = 0; p < size_t(Size * Size); ++p) {
    if (exact.pixels[p * 3] > 0.f) {
      lit.push_back(p);
      continue;
    }
    for (int k = 0; k < 3; ++k) EXPECT_EQ(img.pixels[p * 3 + size_t(k)], 0.f) << "pixel " << p << " lies beyond the light";
  }
  ASSERT_GT(lit.size(), size_t(Size * Size / 2));
  std::stable_sort(lit.begin(), lit.end(), [&](size_t a, size_t b) { return exact.pixels[a * 3] < exact.pixels[b * 3]; });
  const std::vector<size_t> dimmer(lit.begin(), lit.begin() + std::ptrdiff_t(lit.size() / 2)),
      brighter(lit.begin() + std::ptrdiff_t(lit.size() / 2), lit.end());

  std::cout << integrator.testName() << " " << c.name << ", " << lit.size() << " lit pixels:";
  for (int ch = 0; ch < 3; ++ch) {
    const Agreement all = agreement(img, exact, ch, lit), dim = agreement(img, exact, ch, dimmer),
                    bright = agreement(img, exact, ch, brighter), scaled = agreement(img, exact, ch, lit, 1.02);
    std::cout << "\n  channel " << ch << ": ratio " << describe(all) << " (dimmer half " << describe(dim)
              << ", brighter half " << describe(bright) << "; scaled by 1.02: " << describe(scaled) << ")";
    EXPECT_TRUE(all.within(4.0)) << c.name << " channel " << ch << ": " << describe(all);
    EXPECT_TRUE(dim.within(4.0)) << c.name << " channel " << ch << ", dimmer half: " << describe(dim);
    EXPECT_TRUE(bright.within(4.0)) << c.name << " channel " << ch << ", brighter half: " << describe(bright);
    EXPECT_LT(all.standardError, 0.0025) << "the tolerance must stay under 1%, so that a 2% error cannot pass";
    EXPECT_FALSE(scaled.within(4.0)) << "the render scaled by 1.02 must fail: " << describe(scaled);
  }
  std::cout << "\n";
}

INSTANTIATE_TEST_SUITE_P(Integrators, AnalyticLights,
                         ::testing::Combine(::testing::ValuesIn(lptest::pluginsUnderTest()),
                                            ::testing::ValuesIn(lightCases())),
                         [](const ::testing::TestParamInfo<LightParam>& info) {
                           return std::get<0>(info.param).testName() + "_" + std::get<1>(info.param).name;
                         });

}  // namespace
