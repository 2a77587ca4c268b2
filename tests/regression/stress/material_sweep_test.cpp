// Numerical stress of the materials and the geometry: roughness from 1e-4 to 1, IOR from
// 1.0001 to 4, a camera grazing the floor, and a floor of sliver and degenerate triangles. Each
// case is a small scene (a sphere of the material on a diffuse floor, a square light above, a
// dim sky) judged as scaled_scene_test.cpp judges its pairs: the mean of the per-pixel
// differences of two renders against its standard error, |z| < 4, and no NaN, Inf or negative
// sample (renderImage). Every render of the file has seeds of its own: the scenes differ little,
// so renders with equal seeds share much of their noise, and one bright reference (path, seed
// 1, +0.4%) once moved every case of a first version by -0.5% (z down to -4.3). The references
// are path at 1024 spp, the others 64 spp (32 x 32 pixels): a bias of about 1% stands out at
// z ~ 4 or more. Measured (2026-12-18): the 36 bdpt and pcbpt sweep cases within |z| < 3.2
// (-0.56% to +0.52%), the limits within |z| < 1.5, the grazing camera 3.05 (bdpt) and 0.54, the
// slivers within 1.5. The pairs:
// - bdpt and pcbpt against path, for every case (the path tracer needs no adjoint BSDF, no
//   connection and no pdf of the reverse direction, where the extremes break first);
// - the limits: roughness 1e-4 against the smooth BSDF of the same IOR, IOR 1.0001 against
//   the scene without the sphere, slivers and degenerate triangles against the two-triangle floor.
#include "common/integrators.h"
#include "common/pixel_stats.h"
#include "common/render.h"
#include "common/scratch.h"
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace {

struct SceneSpec {
  std::string sphereBsdf;  // empty: no sphere
  std::string floor = "<shape type=\"rectangle\"><transform name=\"toWorld\"><rotate x=\"1\" angle=\"-90\"/>"
                      "<scale value=\"3\"/></transform></shape>";
  std::string camera = "<lookat origin=\"0, 1.5, 4\" target=\"0, 0.5, 0\" up=\"0, 1, 0\"/>";
};

std::string sceneText(const SceneSpec& s) {
  std::ostringstream o;
  o << "<scene version=\"0.6.0\"><integrator type=\"path\"><integer name=\"maxDepth\" value=\"8\"/></integrator>"
    << "<sensor type=\"perspective\"><float name=\"fov\" value=\"40\"/><transform name=\"toWorld\">" << s.camera
    << "</transform><sampler type=\"independent\"><integer name=\"sampleCount\" value=\"4\"/></sampler>"
    << "<film type=\"hdrfilm\"><integer name=\"width\" value=\"32\"/><integer name=\"height\" value=\"32\"/>"
    << "<rfilter type=\"box\"/></film></sensor>" << s.floor;
  if (!s.sphereBsdf.empty())
    o << "<shape type=\"sphere\"><point name=\"center\" x=\"0\" y=\"0.6\" z=\"0\"/><float name=\"radius\" "
         "value=\"0.6\"/>"
      << s.sphereBsdf << "</shape>";
  o << "<shape type=\"rectangle\"><transform name=\"toWorld\"><rotate x=\"1\" angle=\"90\"/><scale value=\"0.7\"/>"
       "<translate y=\"3\" x=\"0.5\"/></transform><emitter type=\"area\"><rgb name=\"radiance\" value=\"6\"/>"
       "</emitter></shape><emitter type=\"constant\"><rgb name=\"radiance\" value=\"0.3\"/></emitter></scene>";
  return o.str();
}

// A new seed for every render of this file.
uint64_t nextSeed() {
  static uint64_t seed = 100;
  return ++seed;
}

lp::Image renderSpec(lptest::ScratchDir& dir, const SceneSpec& spec, const std::string& integrator, uint32_t spp) {
  const uint64_t seed = nextSeed();
  const std::string file = dir.file("case.xml");
  std::ofstream(file) << sceneText(spec);
  lptest::RenderRequest r;
  r.scene = file;
  r.integrator = integrator;
  r.spp = spp;
  r.seed = seed;
  return lptest::renderImage(r);
}

void expectSame(const lp::Image& a, const lp::Image& b, const std::string& what) {
  const lptest::PairedDifference d = lptest::pairedDifference(a, b);
  std::cout << what << ": " << 100.0 * d.relative() << "%, z = " << d.z() << "\n";
  EXPECT_LT(std::abs(d.z()), 4.0) << what << ": the image mean moved by " << 100.0 * d.relative() << "%";
}

std::string rough(const std::string& type, float alpha, const std::string& extra = "") {
  std::ostringstream o;
  o << "<bsdf type=\"" << type << "\"><string name=\"distribution\" value=\"ggx\"/><float name=\"alpha\" value=\""
    << alpha << "\"/>" << extra << "</bsdf>";
  return o.str();
}

// Every material case: bdpt and pcbpt against path.
struct Sweep {
  std::string name, bsdf;
};
std::vector<Sweep> sweeps() {
  std::vector<Sweep> out;
  for (float alpha : {1e-4f, 1e-2f, 0.3f, 1.f}) {
    const std::string a = std::to_string(alpha);
    out.push_back({"roughconductor alpha " + a, rough("roughconductor", alpha, "<string name=\"material\" value=\"Cu\"/>")});
    out.push_back({"roughdielectric alpha " + a, rough("roughdielectric", alpha)});
    out.push_back({"roughplastic alpha " + a, rough("roughplastic", alpha)});
  }
  for (const char* ior : {"1.0001", "1.5", "4"}) {
    out.push_back({std::string("dielectric IOR ") + ior, std::string("<bsdf type=\"dielectric\"><float name=\"intIOR\" value=\"") + ior + "\"/></bsdf>"});
    out.push_back({std::string("roughdielectric alpha 0.1 IOR ") + ior,
                   rough("roughdielectric", 0.1f, std::string("<float name=\"intIOR\" value=\"") + ior + "\"/>")});
  }
  return out;
}

class MaterialSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(MaterialSweep, AgreesWithThePathTracerFromRoughness1e4To1AndIor1To4) {
  const std::string integrator = GetParam();
  lptest::ScratchDir dir("material-sweep-" + integrator);
  for (const Sweep& s : sweeps()) {
    SceneSpec spec;
    spec.sphereBsdf = s.bsdf;
    const lp::Image reference = renderSpec(dir, spec, "path", 1024);
    expectSame(renderSpec(dir, spec, integrator, 64), reference, integrator + ", " + s.name);
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, MaterialSweep, ::testing::Values("bdpt", "pcbpt"));

// The limits, for the path tracer: roughness 1e-4 is the smooth BSDF, IOR 1.0001 is no sphere.
TEST(MaterialLimits, RoughnessTowardsZeroAndIorTowardsOne) {
  lptest::ScratchDir dir("material-limits");
  SceneSpec smooth, rough4;
  smooth.sphereBsdf = "<bsdf type=\"conductor\"><string name=\"material\" value=\"Cu\"/></bsdf>";
  rough4.sphereBsdf = rough("roughconductor", 1e-4f, "<string name=\"material\" value=\"Cu\"/>");
  expectSame(renderSpec(dir, rough4, "path", 1024), renderSpec(dir, smooth, "path", 1024),
             "roughconductor alpha 1e-4 against conductor");
  smooth.sphereBsdf = "<bsdf type=\"dielectric\"/>";
  rough4.sphereBsdf = rough("roughdielectric", 1e-4f);
  expectSame(renderSpec(dir, rough4, "path", 1024), renderSpec(dir, smooth, "path", 1024),
             "roughdielectric alpha 1e-4 against dielectric");
  SceneSpec almostAir, none;
  almostAir.sphereBsdf = "<bsdf type=\"dielectric\"><float name=\"intIOR\" value=\"1.0001\"/></bsdf>";
  expectSame(renderSpec(dir, almostAir, "path", 1024), renderSpec(dir, none, "path", 1024),
             "dielectric IOR 1.0001 against no sphere");
}

// A camera 1e-3 above the floor, looking along it (the floor within 0.1 degree of edge-on):
// bdpt and pcbpt against path.
TEST(GrazingCamera, EveryIntegratorAgreesWithThePathTracer) {
  lptest::ScratchDir dir("grazing-camera");
  SceneSpec spec;
  spec.sphereBsdf = "<bsdf type=\"diffuse\"/>";
  spec.camera = "<lookat origin=\"0, 0.001, 2.9\" target=\"0, 0, -3\" up=\"0, 1, 0\"/>";
  const lp::Image reference = renderSpec(dir, spec, "path", 1024);
  for (const char* integrator : {"bdpt", "pcbpt"})
    expectSame(renderSpec(dir, spec, integrator, 64), reference, std::string(integrator) + " with a grazing camera");
}

// The floor as a fan of 2000 slivers (angles down to 1e-3 degrees at the shared corner) plus
// degenerate triangles (a repeated vertex, three collinear points), against the rectangle.
std::string sliverFloorObj() {
  std::ostringstream o;
  o.precision(9);
  const int n = 1000;
  o << "v -3 0 3\n";  // the fan's centre, corner (-3, 3) of the floor
  // Points along the two far edges: x = 3 (z from 3 to -3), then z = -3 (x from 3 to -3).
  for (int i = 0; i <= n; ++i) o << "v 3 0 " << 3.0 - 6.0 * i / n << "\n";
  for (int i = 1; i <= n; ++i) o << "v " << 3.0 - 6.0 * i / n << " 0 -3\n";
  for (int i = 2; i <= 2 * n + 1; ++i) o << "f 1 " << i << " " << i + 1 << "\n";  // counter-clockwise seen from +y
  o << "f 2 2 3\n"            // a repeated vertex
    << "v 0 0 0\nv 1 0 0\nv 2 0 0\n"
    << "f -3 -2 -1\n";        // three collinear points
  return o.str();
}

TEST(SliverTriangles, AFloorOfSliversAndDegenerateTrianglesLooksLikeTheRectangle) {
  lptest::ScratchDir dir("sliver-floor");
  std::ofstream(dir.file("slivers.obj")) << sliverFloorObj();
  SceneSpec rectangle, slivers;
  rectangle.sphereBsdf = slivers.sphereBsdf = "<bsdf type=\"diffuse\"/>";
  slivers.floor = "<shape type=\"obj\"><string name=\"filename\" value=\"slivers.obj\"/></shape>";
  for (const char* integrator : {"path", "bdpt", "pcbpt"})
    expectSame(renderSpec(dir, slivers, integrator, 64), renderSpec(dir, rectangle, integrator, 64),
               std::string(integrator) + " on a floor of slivers");
}

}  // namespace
