// MIS weights of real bidirectional paths: random sensor and emitter subpaths in small scenes
// (area light, point light, directional light, constant environment, mirror and glass
// spheres), every strategy (s, t) of bdpt's own strategy loop (bidir::runStrategies, through the
// recorder seam of recorded_strategies.h), and for each sampled path
//  - the weights of all its strategies sum to one (balance and power, with and without counts);
//  - the densities the walks and the connection recorded agree with densities recomputed from
//    the finished path, vertex by vertex (so the bookkeeping across connections is right).
#include "core/bidir/densities.h"
#include "core/scene/builder.h"
#include "core/xml/xml.h"
#include "recorded_strategies.h"
#include <gtest/gtest.h>
#include <map>
#include <vector>

using namespace lp;
using namespace lp::bidir;

namespace {

std::string sceneXml(const std::string& lights, const std::string& objects, bool closedBox = true) {
  std::string box = closedBox ? R"(
  <shape type="cube"><boolean name="flipNormals" value="true"/>
    <transform name="toWorld"><scale value="1.5"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf></shape>)"
                              : R"(
  <shape type="rectangle"><transform name="toWorld"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf></shape>)";
  return R"(<scene version="0.6.0">
  <integrator type="path"/>
  <sensor type="perspective"><float name="fov" value="90"/>
    <transform name="toWorld"><lookat origin="0.1, 0.2, 1.3" target="0, 0.4, -1" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/><rfilter type="box"/></film>
  </sensor>)" + box + lights + objects + "\n</scene>";
}

const std::string areaLight = R"(
  <shape type="rectangle"><transform name="toWorld"><scale value="0.4"/><rotate x="1" angle="90"/><translate y="1.45"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 5, 5"/></emitter></shape>)";
const std::string pointLight = R"(
  <emitter type="point"><point name="position" x="0.3" y="1.0" z="-0.2"/><rgb name="intensity" value="3, 3, 3"/></emitter>)";
const std::string sky = R"(
  <emitter type="constant"><rgb name="radiance" value="1, 0.8, 0.6"/></emitter>
  <emitter type="directional"><vector name="direction" x="0.3" y="-1" z="0.2"/><rgb name="irradiance" value="2, 2, 2"/></emitter>)";
const std::string diffuseSphere = R"(
  <shape type="sphere"><point name="center" x="-0.5" y="-0.6" z="-0.3"/><float name="radius" value="0.4"/></shape>)";
const std::string specularSpheres = R"(
  <shape type="sphere"><point name="center" x="0.5" y="-0.8" z="-0.4"/><float name="radius" value="0.35"/>
    <bsdf type="conductor"><string name="material" value="none"/></bsdf></shape>
  <shape type="sphere"><point name="center" x="-0.4" y="-0.7" z="0.2"/><float name="radius" value="0.3"/>
    <bsdf type="dielectric"/></shape>
  <shape type="sphere"><point name="center" x="0.0" y="0.6" z="-0.6"/><float name="radius" value="0.3"/>
    <bsdf type="plastic"/></shape>)";

struct Checked {
  long compared = 0, tight = 0;  // density entries checked, and those within 1e-3
  int paths = 0;
  int withDelta = 0;
  std::map<std::pair<int, int>, int> perStrategy;
};

// Densities of the finished path x_0 .. x_{n-1}, recomputed from the vertices alone, against
// the MIS view the connection produced. Entries that involve a delta lobe's conventional
// density are skipped (the recomputation cannot see which lobe was taken).
struct DensityStats {
  long compared = 0, tight = 0;
};

void expectDensitiesMatch(const Scene& scene, const std::vector<PathVertex>& x, const Emitter& e, const MisPath& mis,
                          const std::string& what, DensityStats& stats) {
  const int n = int(x.size());
  // The walks measured directions from offset ray origins (ray_offset.h) and from sampled
  // unit vectors, the recomputation between stored hit points. A position error e (largest on
  // the analytic spheres) moves a cosine by about e / d, so an entry next to a segment of length
  // d that leaves or reaches a surface at cosine c carries a relative error of about e / (d c):
  // measured here, about 2.5e-5 / (d c). A bookkeeping error (wrong neighbour, transport mode
  // or measure) is off by factors, in most paths. So, per entry:
  //  - within 1% when every segment near it has d c >= 0.01 (the largest difference measured
  //    was 0.29%; closed_form_densities_test checks the plain-geometry case to 1e-4);
  //  - within 5% otherwise (largest measured: 1.4%, a 0.08 segment at cosine 0.03);
  //  - segments shorter than 0.05 (hits near the box's corners) amplify the offset noise most:
  //    entries next to them take part only in the caller's count, 99% of all within 1e-3.
  auto nearSegment = [&](int i, auto&& isBad) {
    for (int k = std::max(i - 2, 0); k < std::min(i + 2, n - 1); ++k)
      if (!x[k].atInfinity() && !x[k + 1].atInfinity() && isBad(x[k], x[k + 1])) return true;
    return false;
  };
  auto isShort = [](const PathVertex& a, const PathVertex& b) { return glm::length(b.p() - a.p()) < 0.05f; };
  auto isIllConditioned = [](const PathVertex& a, const PathVertex& b) {
    const Vec3 d = b.p() - a.p();
    const float len = glm::length(d);
    float cosine = 1.f;
    if (a.hasNormal()) cosine = std::min(cosine, std::abs(glm::dot(a.ng(), d)) / len);
    if (b.hasNormal()) cosine = std::min(cosine, std::abs(glm::dot(b.ng(), d)) / len);
    return len * cosine < 0.01f;
  };
  auto nearAt = [&](int i, double got, double want, const std::string& label) {
    if (!nearSegment(i, isShort)) {
      const double tolerance = nearSegment(i, isIllConditioned) ? 5e-2 : 1e-2;
      EXPECT_NEAR(got, want, tolerance * std::abs(want) + 1e-12) << what << ": " << label;
    }
    ++stats.compared;
    if (std::abs(got - want) <= 1e-3 * std::abs(want) + 1e-12) ++stats.tight;
  };
  nearAt(0, mis.vertices[0].pdfLight, pdfEmitterOrigin(scene, e, x[0], x[1]), "pdfLight(x_0)");
  if (n > 2) nearAt(1, mis.vertices[1].pdfLight, pdfEmission(e, x[0], x[1]), "pdfLight(x_1)");
  for (int i = 2; i < n - 1; ++i)
    if (!mis.vertices[i - 1].delta)
      nearAt(i, mis.vertices[i].pdfLight, pdfNext(scene, &x[i - 2], x[i - 1], x[i], TransportMode::Importance),
           "pdfLight(x_" + std::to_string(i) + ")");
  EXPECT_EQ(mis.vertices[n - 1].pdfLight, 0.0) << what << ": a pinhole cannot be hit";
  nearAt(n - 1, mis.vertices[n - 1].pdfSensor, 1.0, "pdfSensor(sensor)");
  nearAt(n - 2, mis.vertices[n - 2].pdfSensor, pdfNext(scene, nullptr, x[n - 1], x[n - 2], TransportMode::Radiance),
       "pdfSensor(x_{n-2})");
  for (int i = n - 3; i >= 0; --i)
    if (!mis.vertices[i + 1].delta) {
      const double want = (i == 0 && e.isDelta()) ? 0.0
                                                  : pdfNext(scene, &x[i + 2], x[i + 1], x[i], TransportMode::Radiance);
      nearAt(i, mis.vertices[i].pdfSensor, want, "pdfSensor(x_" + std::to_string(i) + ")");
    }
}

void expectWeightsSumToOne(const MisPath& mis, const std::string& what) {
  std::vector<double> counts(size_t(mis.n) + 1);
  for (size_t i = 0; i < counts.size(); ++i) counts[i] = 0.5 + 0.37 * double(i % 4);
  for (MisHeuristic h : {MisHeuristic::Balance, MisHeuristic::Power})
    for (const double* c : {static_cast<const double*>(nullptr), static_cast<const double*>(counts.data())}) {
      double sum = 0.0;
      for (int s = 0; s <= mis.n; ++s) sum += misWeight(mis.vertices, mis.n, s, c, h);
      EXPECT_NEAR(sum, 1.0, 1e-9) << what;
    }
}

// Runs `samples` pixel samples of bdpt's own walks and strategy loop (recorded_strategies.h), once
// with next-event estimation and once with s = 1 through the emitter walk's y_0, and checks
// every sample the recorder takes.
Checked checkScene(const std::string& xml, int samples) {
  auto scene = buildScene(parseSceneString(xml, "bidir-test.xml"));
  auto sampler = scene->sensor().sampler().clone();
  Checked checked;
  for (bool sampleDirect : {true, false}) {
    BidirOptions options;
    options.maxDepth = 6;
    options.rrDepth = 3;
    options.sampleDirect = sampleDirect;
    lptest::StrategyRun run(*scene, options);
    for (int i = 0; i < samples; ++i) {
      const Vec2i pixel(i % 16, (i / 16) % 16);
      sampler->startPixelSample(pixel, uint32_t(i) + (sampleDirect ? 0u : uint32_t(samples)));
      run.pixelSample(pixel, *sampler, [&](const lptest::RecordedSample& r) {
        const MisPath& mis = *r.mis;
        const std::string what = "sample " + std::to_string(i) + (sampleDirect ? "" : " without sampleDirect") + " (s=" +
                                 std::to_string(r.s) + ", t=" + std::to_string(r.t) + ")";
        ASSERT_EQ(mis.n, int(r.x.size())) << what;
        expectWeightsSumToOne(mis, what);
        DensityStats stats;
        expectDensitiesMatch(*scene, r.x, *r.emitter, mis, what, stats);
        checked.compared += stats.compared;
        checked.tight += stats.tight;
        ++checked.paths;
        ++checked.perStrategy[{r.s, r.t}];
        for (int k = 0; k < mis.n; ++k)
          if (mis.vertices[k].delta) {
            ++checked.withDelta;
            break;
          }
      });
    }
  }
  EXPECT_GE(double(checked.tight), 0.99 * double(checked.compared))
      << checked.tight << " of " << checked.compared << " densities agree to 1e-3";
  return checked;
}

}  // namespace

TEST(BidirPathWeights, AreaLightInADiffuseBox) {
  const Checked c = checkScene(sceneXml(areaLight, diffuseSphere), 600);
  EXPECT_GT(c.paths, 3000);
  for (auto st : {std::pair{0, 2}, {1, 2}, {1, 1}, {2, 2}, {2, 1}, {0, 4}, {3, 2}, {2, 3}, {4, 1}})
    EXPECT_GT(c.perStrategy.count(st) ? c.perStrategy.at(st) : 0, 5) << "strategy s=" << st.first << " t=" << st.second;
}

TEST(BidirPathWeights, PointLightHasNoHittingStrategy) {
  const Checked c = checkScene(sceneXml(pointLight, diffuseSphere), 600);
  EXPECT_GT(c.paths, 2000);
  EXPECT_EQ(c.perStrategy.count({0, 3}), 0u) << "a point light cannot be hit";
  EXPECT_GT(c.perStrategy.count({1, 3}) ? c.perStrategy.at({1, 3}) : 0, 50);
  EXPECT_GT(c.perStrategy.count({3, 1}) ? c.perStrategy.at({3, 1}) : 0, 50);
}

TEST(BidirPathWeights, SpecularVerticesWithAreaAndPointLights) {
  const Checked c = checkScene(sceneXml(areaLight + pointLight, specularSpheres + diffuseSphere), 800);
  EXPECT_GT(c.paths, 3000);
  EXPECT_GT(c.withDelta, 100) << "paths through the mirror and the glass must be among those checked";
}

TEST(BidirPathWeights, EnvironmentAndDirectionalLight) {
  const Checked c = checkScene(sceneXml(sky, diffuseSphere, false), 3000);
  EXPECT_GT(c.paths, 2000);
  EXPECT_GT(c.perStrategy.count({0, 2}) ? c.perStrategy.at({0, 2}) : 0, 20) << "rays that see the sky";
  EXPECT_GT(c.perStrategy.count({2, 2}) ? c.perStrategy.at({2, 2}) : 0, 20);
}
