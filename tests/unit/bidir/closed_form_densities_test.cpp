// The area densities of bidirectional paths against closed forms written out here by hand, not
// recomputed with the functions the connections call (core/bidir/densities.h): a floor and a
// parallel ceiling (diffuse), two one-sided rectangular lights just under the ceiling, and a
// pinhole camera. Paths of 2 to 4 vertices come from bdpt's own walks and strategy loop
// (recorded_strategies.h); for each, every MisVertex entry that buildMisPath produced and the
// recorder's MIS weight must match the formulas to 1e-4 relative:
//   pdfLight(x_0)   = pmf(light) / area(light)                 (position, times selection)
//   pdfLight(x_1)   = cos_0 / pi * |cos_1| / d_01^2            (cosine-weighted emission)
//   pdfLight(x_i)   = cos / pi at x_{i-1}, times |cos_i| / d^2   (diffuse)
//   pdfSensor(x_c)  = 1,  pdfLight(x_c) = 0                     (pinhole)
//   pdfSensor(x_i)  = 1 / (A_img cos_c^3) * |cos_i| / d^2 next to the camera (A_img: image
//                     plane area at unit distance, PBRT 3rd ed. sec. 16.1.1), diffuse otherwise;
//   weight(s)       = p_s / sum_i p_i, with p_i the product of the pdfLight of x_0 .. x_{i-1}
//                     and the pdfSensor of x_i .. x_{n-1} (the balance heuristic, by products).
// Broken variants this test rejected (the path_weights test passed all three, since it
// recomputes with the functions the connections call and does not look at the recorder):
//  - pdfWe with cos^4 in place of cos^3 (perspective.cpp): "sample 0 (s=2, t=2): x_2 ...
//    pdfSensor got 0.04875 want 0.03822", and the weights after it;
//  - pdfEmitterOrigin without the selection pmf (densities.cpp): "x_0 pdfLight got 1.0000
//    want 0.95694" (the large light's pmf 0.957 over its area 1);
//  - the recorder weighing with the power heuristic while configured for balance
//    (strategies.cpp): "sample 0 (s=2, t=2): weight got 0.6219 want 0.4710".
#include "core/scene/builder.h"
#include "core/xml/xml.h"
#include "recorded_strategies.h"
#include <cmath>
#include <map>
#include <string>

using namespace lp;
using namespace lp::bidir;

namespace {

// The scene, and every number the closed forms need, stated once.
constexpr float FovX = 70.f;            // degrees along x
constexpr int FilmW = 24, FilmH = 16;   // aspect 1.5: tan(fov_y / 2) = tan(fov_x / 2) / 1.5
const Vec3 CameraOrigin(0.f, 1.f, 3.f), CameraTarget(0.f, 0.8f, 0.f);
constexpr float CeilingY = 2.f, LightY = 1.9f;
struct RectLight {
  float cx, cz, half, radiance;
};
const RectLight Lights[2] = {{0.f, 0.f, 0.5f, 4.f}, {0.8f, -0.5f, 0.15f, 2.f}};

std::string sceneXml() {
  auto f = [](float v) { return std::to_string(v); };
  std::string xml = R"(<scene version="0.6.0">
  <sensor type="perspective"><float name="fov" value=")" + f(FovX) + R"("/>
    <transform name="toWorld"><lookat origin=")" + f(CameraOrigin.x) + "," + f(CameraOrigin.y) + "," + f(CameraOrigin.z) +
                    R"(" target=")" + f(CameraTarget.x) + "," + f(CameraTarget.y) + "," + f(CameraTarget.z) + R"(" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value=")" + std::to_string(FilmW) + R"("/><integer name="height" value=")" +
                    std::to_string(FilmH) + R"("/><rfilter type="box"/></film>
  </sensor>
  <shape type="rectangle"><transform name="toWorld"><scale value="2"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="2"/><rotate x="1" angle="90"/><translate y=")" +
                    f(CeilingY) + R"("/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf></shape>)";
  for (const RectLight& l : Lights)
    xml += R"(
  <shape type="rectangle"><transform name="toWorld"><scale value=")" + f(l.half) + R"("/><rotate x="1" angle="90"/><translate x=")" +
           f(l.cx) + R"(" y=")" + f(LightY) + R"(" z=")" + f(l.cz) + R"("/></transform>
    <emitter type="area"><rgb name="radiance" value=")" + f(l.radiance) + "," + f(l.radiance) + "," + f(l.radiance) +
           R"("/></emitter></shape>)";
  return xml + "\n</scene>";
}

constexpr double Pi = 3.14159265358979323846;

// Which light a point on the light plane belongs to (-1: none).
int lightAt(const Vec3& p) {
  for (int i = 0; i < 2; ++i)
    if (std::abs(p.y - LightY) < 1e-3f && std::abs(p.x - Lights[i].cx) <= Lights[i].half + 1e-4f &&
        std::abs(p.z - Lights[i].cz) <= Lights[i].half + 1e-4f)
      return i;
  return -1;
}

// Selection by power: radiance times area (times pi for both, which cancels).
double lightPmf(int i) {
  auto power = [](const RectLight& l) { return double(l.radiance) * 4.0 * l.half * l.half; };
  return power(Lights[i]) / (power(Lights[0]) + power(Lights[1]));
}
double lightArea(int i) { return 4.0 * double(Lights[i].half) * Lights[i].half; }

// The normal of the plane a scattering point lies on: floor up, ceiling and lights down.
bool planeNormal(const Vec3& p, glm::dvec3& n) {
  if (std::abs(p.y) < 1e-3f) n = {0, 1, 0};
  else if (std::abs(p.y - CeilingY) < 1e-3f || std::abs(p.y - LightY) < 1e-3f) n = {0, -1, 0};
  else return false;
  return true;
}

struct ClosedForm {
  std::vector<double> pdfLight, pdfSensor;
  std::string error;    // non-empty: a vertex the closed forms do not describe
};

ClosedForm closedForm(const std::vector<PathVertex>& x) {
  const int n = int(x.size());
  ClosedForm c;
  c.pdfLight.assign(size_t(n), 0.0);
  c.pdfSensor.assign(size_t(n), 0.0);
  std::vector<glm::dvec3> p(static_cast<size_t>(n)), nrm(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) p[i] = glm::dvec3(x[i].p());
  const int light = lightAt(x[0].p());
  if (light < 0) return c.error = "x_0 is on no light", c;
  nrm[0] = {0, -1, 0};
  for (int i = 1; i < n - 1; ++i)
    if (!planeNormal(x[i].p(), nrm[i])) return c.error = "x_" + std::to_string(i) + " is on no plane", c;
  if (glm::length(p[n - 1] - glm::dvec3(CameraOrigin)) > 1e-5) return c.error = "x_{n-1} is not the pinhole", c;

  auto cosAt = [&](int at, int towards) {
    return glm::dot(nrm[at], glm::normalize(p[towards] - p[at]));
  };
  auto dist2 = [&](int a, int b) { return glm::dot(p[a] - p[b], p[a] - p[b]); };
  // Diffuse scattering at `at` towards `to`, per unit area at `to`.
  auto diffuse = [&](int at, int to) { return std::max(0.0, cosAt(at, to)) / Pi * std::abs(cosAt(to, at)) / dist2(at, to); };

  c.pdfLight[0] = lightPmf(light) / lightArea(light);
  if (n >= 3) c.pdfLight[1] = diffuse(0, 1);  // cosine-weighted emission: the same cos / pi
  for (int i = 2; i <= n - 2; ++i) c.pdfLight[i] = diffuse(i - 1, i);
  c.pdfLight[n - 1] = 0.0;

  const double tanX = std::tan(0.5 * double(FovX) * Pi / 180.0);
  const double tanY = tanX / (double(FilmW) / FilmH);
  const double imagePlaneArea = 4.0 * tanX * tanY;
  const glm::dvec3 forward = glm::normalize(glm::dvec3(CameraTarget - CameraOrigin));
  const int c1 = n - 2;  // the vertex next to the camera
  const double cosCamera = glm::dot(forward, glm::normalize(p[c1] - p[n - 1]));
  c.pdfSensor[n - 1] = 1.0;
  c.pdfSensor[c1] = 1.0 / (imagePlaneArea * cosCamera * cosCamera * cosCamera) * std::abs(cosAt(c1, n - 1)) / dist2(c1, n - 1);
  for (int i = n - 3; i >= 0; --i) c.pdfSensor[i] = diffuse(i + 1, i);
  return c;
}

// The balance heuristic from products of the closed-form densities (all counts one: bdpt).
double closedFormWeight(const ClosedForm& c, int s) {
  const int n = int(c.pdfLight.size());
  auto density = [&](int k) {
    double p = 1.0;
    for (int i = 0; i < k; ++i) p *= c.pdfLight[i];
    for (int i = k; i < n; ++i) p *= c.pdfSensor[i];
    return p;
  };
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) sum += density(k);
  return density(s) / sum;
}

// The largest difference seen on the code was 1.3e-5 relative (float positions and directions).
bool near(double got, double want) { return std::abs(got - want) <= 1e-4 * std::abs(want); }

struct Tally {
  std::map<std::pair<int, int>, int> checked;  // (s, t) -> paths compared
};

void checkPaths(bool sampleDirect, int samples, Tally& tally) {
  auto scene = buildScene(parseSceneString(sceneXml(), "closed-form-test.xml"));
  BidirOptions options;
  options.maxDepth = 3;  // paths of up to 4 vertices
  options.sampleDirect = sampleDirect;
  lptest::StrategyRun run(*scene, options);
  auto sampler = scene->sensor().sampler().clone();
  int failures = 0;
  for (int i = 0; i < samples && failures < 20; ++i) {
    const Vec2i pixel(i % FilmW, (i / FilmW) % FilmH);
    sampler->startPixelSample(pixel, uint32_t(i));
    run.pixelSample(pixel, *sampler, [&](const lptest::RecordedSample& r) {
      const int n = int(r.x.size());
      const std::string what = "sample " + std::to_string(i) + " (s=" + std::to_string(r.s) + ", t=" + std::to_string(r.t) + ")";
      const ClosedForm c = closedForm(r.x);
      if (!c.error.empty()) {
        ADD_FAILURE() << what << ": " << c.error;
        ++failures;
        return;
      }
      ASSERT_EQ(r.mis->n, n) << what;
      bool ok = true;
      for (int k = 0; k < n; ++k) {
        const MisVertex& v = r.mis->vertices[k];
        if (!near(v.pdfLight, c.pdfLight[k]) || !near(v.pdfSensor, c.pdfSensor[k]) || v.delta) {
          ADD_FAILURE() << what << ": x_" << k << " pdfLight got " << v.pdfLight << " want " << c.pdfLight[k]
                        << ", pdfSensor got " << v.pdfSensor << " want " << c.pdfSensor[k] << ", delta " << v.delta;
          ok = false;
        }
      }
      const double w = closedFormWeight(c, r.s);
      if (!near(r.weight, w)) {
        ADD_FAILURE() << what << ": weight got " << r.weight << " want " << w;
        ok = false;
      }
      if (!ok) ++failures;
      ++tally.checked[{r.s, r.t}];
    });
  }
}

void expectEveryStrategyOfThreeAndFourVertices(const Tally& tally) {
  for (int n = 3; n <= 4; ++n)
    for (int s = 0; s < n; ++s) {
      const auto it = tally.checked.find({s, n - s});
      EXPECT_GE(it == tally.checked.end() ? 0 : it->second, 100) << "strategy s=" << s << " t=" << n - s;
    }
}

}  // namespace

TEST(BidirClosedFormDensities, TwoPlanesTwoLightsWithNextEventEstimation) {
  Tally tally;
  checkPaths(true, 40000, tally);
  expectEveryStrategyOfThreeAndFourVertices(tally);
}

// s = 1 through the emitter walk's own y_0 (sampleDirect = false): x_0's density then comes
// from the walk, not from the connection.
TEST(BidirClosedFormDensities, TwoPlanesTwoLightsThroughTheEmitterWalk) {
  Tally tally;
  checkPaths(false, 40000, tally);
  expectEveryStrategyOfThreeAndFourVertices(tally);
}
