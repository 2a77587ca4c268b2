// bdpt and pcbpt against path on a smooth-shaded mesh: a coarse OBJ sphere (8 segments around,
// 4 rings, so that its faces are up to 45 degrees wide) whose vertex normals are the exact sphere
// normals, above a floor, under a square area light. Shading normals that differ from the geometric
// ones make BSDFs non-symmetric; light subpaths (light tracing, connections from light vertices)
// need the adjoint correction |wi.ns| |wo.ng| / (|wi.ng| |wo.ns|) of Veach's thesis, section 5.3
// (BSDF::shadingNormalCorrection, src/core/bsdf/bsdf.cpp), and `path`, which never evaluates a
// BSDF in importance mode, is the reference.
//
// The bias test of ../shared/references/README.md (tests/common/render.h, lptest::biasTest) with
// two path renders of other seeds as the reference halves: 4x4 block averages, ratio <= 1.3 and
// channel means within 1%. The standard error of the difference of the means (from the per-pixel
// differences of each pair of renders) must stay under 0.25%, so that the 1% is at least four of
// them.
//
// Measured (path 2 x 256 spp, bdpt and pcbpt 2 x 64 spp, 64 x 64 pixels): bdpt ratio 0.866, means
// x1.0011 +- 0.0013; pcbpt 0.871, x1.0010 +- 0.0013. Over eight other seed pairs bdpt's ratio
// ranged from 0.70 to 1.19.
// Broken variant tried: BSDF::shadingNormalCorrection returning 1 (no correction). Both failed:
// bdpt ratio 32.2 and means x1.025 +- 0.0013 (pcbpt 32.2, x1.025).
#include "common/integrators.h"
#include "common/render.h"
#include "common/scratch.h"
#include <cmath>
#include <gtest/gtest.h>
#include <fstream>
#include <sstream>

namespace {

constexpr double Pi = 3.14159265358979323846;

// A UV sphere of `segments` x `rings` around the origin, radius 1, with its exact normals as
// vertex normals; every triangle wound counter-clockwise seen from outside.
std::string uvSphereObj(int segments, int rings) {
  std::ostringstream obj;
  obj << "# UV sphere, " << segments << " x " << rings << ", exact vertex normals\n";
  struct P {
    double x, y, z;
  };
  std::vector<P> points;
  auto vertex = [&](double theta, double phi) {
    const P p{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    points.push_back(p);
    obj << "v " << p.x << " " << p.y << " " << p.z << "\nvn " << p.x << " " << p.y << " " << p.z << "\n";
    return int(points.size());  // 1-based
  };
  const int top = vertex(0, 0);
  std::vector<std::vector<int>> ring(size_t(rings - 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) ring[size_t(i - 1)].push_back(vertex(Pi * i / rings, 2 * Pi * j / segments));
  const int bottom = vertex(Pi, 0);
  auto triangle = [&](int a, int b, int c) {
    const P &pa = points[size_t(a - 1)], &pb = points[size_t(b - 1)], &pc = points[size_t(c - 1)];
    const P u{pb.x - pa.x, pb.y - pa.y, pb.z - pa.z}, v{pc.x - pa.x, pc.y - pa.y, pc.z - pa.z};
    const P n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    const bool outward = n.x * (pa.x + pb.x + pc.x) + n.y * (pa.y + pb.y + pc.y) + n.z * (pa.z + pb.z + pc.z) > 0;
    if (!outward) std::swap(b, c);
    obj << "f " << a << "//" << a << " " << b << "//" << b << " " << c << "//" << c << "\n";
  };
  for (int j = 0; j < segments; ++j) {
    const int k = (j + 1) % segments;
    triangle(top, ring[0][size_t(j)], ring[0][size_t(k)]);
    for (int i = 0; i + 1 < rings - 1; ++i) {
      triangle(ring[size_t(i)][size_t(j)], ring[size_t(i + 1)][size_t(j)], ring[size_t(i + 1)][size_t(k)]);
      triangle(ring[size_t(i)][size_t(j)], ring[size_t(i + 1)][size_t(k)], ring[size_t(i)][size_t(k)]);
    }
    triangle(bottom, ring[size_t(rings - 2)][size_t(k)], ring[size_t(rings - 2)][size_t(j)]);
  }
  return obj.str();
}

// The sphere (radius 0.5) 0.15 above a floor, lit by a square light above and in front of it. No
// two surfaces touch (a contact or a corner makes the geometric term of connections singular).
// The sphere fills most of the frame, so that most of the 4x4 blocks see it: with the sphere
// small in the frame, a few bright blocks carried the bias test's noise estimate, and seed pairs
// that a render of 8 times the samples showed unbiased gave ratios up to 2.
std::string sceneXml(const std::string& objFile) {
  return R"(<scene version="0.6.0">
  <integrator type="path"/>
  <sensor type="perspective"><float name="fov" value="40"/>
    <transform name="toWorld"><lookat origin="0, 1.1, 1.7" target="0, 0.6, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="64"/><rfilter type="box"/></film>
  </sensor>
  <shape type="obj"><string name="filename" value=")" +
         objFile + R"("/>
    <transform name="toWorld"><scale value="0.5"/><rotate y="1" angle="10"/><translate y="0.65"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.7, 0.6"/></bsdf>
  </shape>
  <shape type="rectangle"> <!-- floor, normal +y -->
    <transform name="toWorld"><scale value="2"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
  </shape>
  <shape type="rectangle"> <!-- light, normal -y -->
    <transform name="toWorld"><scale value="0.3"/><rotate x="1" angle="90"/><translate x="0.6" y="1.8" z="0.8"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="12, 12, 12"/></emitter>
  </shape>
</scene>
)";
}

struct SmoothMeshScene {
  std::string file;
  SmoothMeshScene() {
    const std::string dir = lptest::processScratchDir("smooth-mesh");
    const std::string obj = dir + "/sphere-8x4.obj";
    std::ofstream(obj) << uvSphereObj(8, 4);
    file = dir + "/scene.xml";
    std::ofstream(file) << sceneXml(obj);
  }
};

lp::Image renderSmoothMesh(const std::string& integrator, uint32_t spp, uint64_t seed,
                           const std::vector<std::pair<std::string, std::string>>& params = {}) {
  static const SmoothMeshScene scene;
  lptest::RenderRequest r;
  r.scene = scene.file;
  r.integrator = integrator;
  r.params = params;
  r.spp = spp;
  r.seed = seed;
  return lptest::renderImage(r);
}

// The reference: two path renders (computed once per process) and their average.
const lptest::Reference& pathReference() {
  static const lptest::Reference ref = [] {
    lptest::Reference r;
    r.halfA = renderSmoothMesh("path", 256, 101);
    r.halfB = renderSmoothMesh("path", 256, 102);
    r.full = lp::scaledAverage(r.halfA, r.halfB);
    return r;
  }();
  return ref;
}

// The standard error of mean((a1 + a2) / 2) - mean((b1 + b2) / 2) over the pixels of channel c,
// relative to the second mean: per pixel, (x1 - x2)^2 / 4 estimates the variance of the average.
double relativeErrorOfMeanDifference(const lp::Image& a1, const lp::Image& a2, const lp::Image& b1, const lp::Image& b2,
                                     int c) {
  const size_t n = size_t(a1.width) * a1.height;
  double varA = 0, varB = 0, meanB = 0;
  for (size_t i = 0; i < n; ++i) {
    const size_t k = i * 3 + size_t(c);
    varA += std::pow(double(a1.pixels[k]) - a2.pixels[k], 2) / 4;
    varB += std::pow(double(b1.pixels[k]) - b2.pixels[k], 2) / 4;
    meanB += 0.5 * (b1.pixels[k] + b2.pixels[k]);
  }
  return std::sqrt(varA + varB) / double(n) / (meanB / double(n));
}

class SmoothMesh : public ::testing::TestWithParam<lptest::IntegratorUnderTest> {};

TEST_P(SmoothMesh, BidirectionalAgreesWithPath) {
  const std::string integrator = GetParam().testName();
  const lptest::Reference& ref = pathReference();
  const lp::Image a1 = renderSmoothMesh(GetParam().name, 64, 1, GetParam().params),
                  a2 = renderSmoothMesh(GetParam().name, 64, 2, GetParam().params);
  const lp::BiasTestResult r = lptest::biasTest(a1, a2, ref);
  std::cout << integrator << " against path: " << r.report << "\n";
  EXPECT_TRUE(r.pass) << r.report;
  for (int c = 0; c < 3; ++c) {
    const double err = relativeErrorOfMeanDifference(a1, a2, ref.halfA, ref.halfB, c);
    std::cout << "  channel " << c << ": mean ratio " << r.meanRatio[size_t(c)] << " +- " << err << "\n";
    EXPECT_LT(err, 0.0025) << "channel " << c << ": the 1% on the means must be at least four standard errors";
  }
}

std::vector<lptest::IntegratorUnderTest> bidirectionalIntegrators() {
  std::vector<lptest::IntegratorUnderTest> out;
  for (const auto& i : lptest::pluginsUnderTest())
    if (i.name != "path") out.push_back(i);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Integrators, SmoothMesh, ::testing::ValuesIn(bidirectionalIntegrators()),
                         [](const ::testing::TestParamInfo<lptest::IntegratorUnderTest>& info) { return info.param.testName(); });

}  // namespace
