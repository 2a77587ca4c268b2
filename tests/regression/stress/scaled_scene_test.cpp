// Numerical stress: a scene and its uniformly scaled copy have the same radiance image, and a
// small light of constant power lights the room the same however small it is. Each pair is
// judged pixel by pixel: the mean of the per-pixel differences against its standard error (the
// image's structure cancels in the differences, so a few percent of bias stands far out of the
// noise), and no sample may be NaN, Inf or negative (renderExpectingValidSamples).
//
// Broken variants rejected (measured): ray offsets with the fixed constants of Waechter and
// Binder at every scene size (bdpt on the Cornell box scaled by 1e-4 3.3% dark, z = -11.8; pcbpt
// 3.4%, z = -12.2); the sphere's cone height 1 - cos(theta_max) formed in float (the path tracer
// renders radii 1e-4 and 1e-5 black, radius 1e-2 46% dark).
#include "common/integrators.h"
#include "common/paths.h"
#include "common/pixel_stats.h"
#include "common/render.h"
#include "common/scratch.h"
#include <cmath>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>

namespace {

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
}

// The Cornell box with every transform followed by a uniform scale, clip planes scaled alike.
std::string scaledCornellBox(double scale) {
  std::string text = readText(lptest::sourceDir() + "/scenes/cornell-box/scene.xml");
  std::ostringstream s;
  s.precision(17);
  s << scale;
  replaceAll(text, "</transform>", "<scale value=\"" + s.str() + "\"/></transform>");
  std::ostringstream clip;
  clip.precision(17);
  clip << "<float name=\"nearClip\" value=\"" << 1e-2 * scale << "\"/><float name=\"farClip\" value=\"" << 1e4 * scale
       << "\"/>";
  replaceAll(text, "<sensor type=\"perspective\">", "<sensor type=\"perspective\">" + clip.str());
  return text;
}

lp::Image render(const std::string& file, const std::string& integrator, uint64_t seed, uint32_t spp) {
  lptest::RenderRequest r;
  r.scene = file;
  r.integrator = integrator;
  r.defines = {{"width", "32"}, {"height", "32"}, {"maxDepth", "6"}};
  r.spp = spp;
  r.seed = seed;
  return lptest::renderImage(r);
}

class ScaledScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ScaledScene, TheCornellBoxLooksTheSameAtEveryScale) {
  const std::string integrator = GetParam();
  lptest::ScratchDir dir("scaled-cornell");
  const std::string unit = dir.file("unit.xml");
  std::ofstream(unit) << scaledCornellBox(1.0);
  const lp::Image reference = render(unit, integrator, 1, 64);
  for (double scale : {1e-4, 1e-2, 1e2, 1e5}) {
    const std::string file = dir.file("scaled.xml");
    std::ofstream(file) << scaledCornellBox(scale);
    const lp::Image img = render(file, integrator, 2, 64);
    const lptest::PairedDifference d = lptest::pairedDifference(img, reference);
    std::cout << integrator << " at scale " << scale << ": mean " << d.reference + d.mean << " against "
              << d.reference << " (" << 100.0 * d.relative() << "%), z = " << d.z() << "\n";
    EXPECT_LT(std::abs(d.z()), 4.0) << integrator << " at scale " << scale << ": the image mean moved by "
                                    << 100.0 * d.relative() << "%";
  }
}

// Renders the scene at each size against the middle size, with the same integrator: the image
// mean must not move (a light of constant power lights the room alike however small it is).
void expectSameLightingAtEverySize(const std::string& integrator, const std::string& what,
                                   const std::function<std::string(double)>& sceneOfSize, double middle,
                                   std::initializer_list<double> sizes) {
  lptest::ScratchDir dir("small-" + what + "-" + integrator);
  const std::string middleFile = dir.file("middle.xml");
  std::ofstream(middleFile) << sceneOfSize(middle);
  lptest::RenderRequest r;
  r.integrator = integrator;
  r.spp = 64;
  r.scene = middleFile;
  r.seed = 1;
  const lp::Image reference = lptest::renderImage(r);
  ASSERT_GT(lptest::pairedDifference(reference, reference).reference, 0.0) << "the room must be lit";
  for (double size : sizes) {
    const std::string file = dir.file("sized.xml");
    std::ofstream(file) << sceneOfSize(size);
    r.scene = file;
    r.seed = 2;
    const lptest::PairedDifference d = lptest::pairedDifference(lptest::renderImage(r), reference);
    std::cout << integrator << " with a " << what << " light of size " << size << ": " << 100.0 * d.relative()
              << "% against size " << middle << ", z = " << d.z() << "\n";
    EXPECT_LT(std::abs(d.z()), 4.0) << integrator << " with a " << what << " light of size " << size;
  }
}

// The room of the small-light tests: a diffuse floor and wall seen by a 32 x 32 camera, with
// `light` (a shape with an area emitter) added.
std::string roomWithLight(const std::string& light) {
  std::ostringstream s;
  s << "<scene version=\"0.6.0\"><integrator type=\"path\"/>"
    << "<sensor type=\"perspective\"><float name=\"fov\" value=\"60\"/><transform name=\"toWorld\">"
    << "<lookat origin=\"0, 1, 3\" target=\"0, 0.5, 0\" up=\"0, 1, 0\"/></transform>"
    << "<sampler type=\"independent\"><integer name=\"sampleCount\" value=\"4\"/></sampler>"
    << "<film type=\"hdrfilm\"><integer name=\"width\" value=\"32\"/><integer name=\"height\" value=\"32\"/>"
    << "<rfilter type=\"box\"/></film></sensor>"
    << "<shape type=\"rectangle\"><transform name=\"toWorld\"><rotate x=\"1\" angle=\"-90\"/><scale value=\"2\"/>"
    << "</transform></shape>"
    << "<shape type=\"rectangle\"><transform name=\"toWorld\"><scale value=\"2\"/><translate z=\"-1\" y=\"1\"/>"
    << "</transform></shape>"
    << light << "</scene>";
  return s.str();
}

// A small sphere light of constant power over a diffuse floor and wall: its radius from 1e-2
// down to 1e-5 of the room (radiance grows as 1/r^2), against radius 1e-3. The light hangs
// behind the camera: seen directly, it would add a term of constant mean but with a variance
// that grows as 1/r^2 for the path tracer (camera rays hit it with probability ~r^2).
std::string smallSphereScene(double radius) {
  const double radiance = 1.0 / (radius * radius) * 1e-4;  // power ~ radiance * r^2: constant
  std::ostringstream s;
  s.precision(17);
  s << "<shape type=\"sphere\"><point name=\"center\" x=\"0\" y=\"2\" z=\"3.5\"/><float name=\"radius\" value=\""
    << radius << "\"/><emitter type=\"area\"><rgb name=\"radiance\" value=\"" << radiance << "\"/></emitter></shape>";
  return roomWithLight(s.str());
}

// Every integrator. bdpt and pcbpt were 2% (radius 1e-3) to 5% (1e-4) too bright here while
// the sphere's cone sampling intersected a float direction with the sphere: the sampled points
// crowded onto the silhouette, the value (Le times the solid angle) stayed right, but bdpt's MIS
// weights, which depend on the point's cosine, did not (stat/shape has the sampling test).
class SmallSphereLight : public ::testing::TestWithParam<std::string> {};

// Radius 1e-2 is under a hundredth of the light's distance: its finite size changes the
// irradiance by about (r/d)^2 = 1e-5, far below the noise.
TEST_P(SmallSphereLight, OfConstantPowerLightsTheRoomAlike) {
  expectSameLightingAtEverySize(GetParam(), "sphere", smallSphereScene, 1e-3, {1e-2, 1e-4, 1e-5});
}

// The same for a one-sided square light facing the floor, side 2 s from 1e-2 down to 1e-5 of the
// room at constant power (radiance ~ 1/s^2), against s = 1e-3. Its samples are points on a
// square of area 4 s^2 (pdf 1 / (4 s^2) in area, ~1e10 at the smallest), converted to solid
// angle by d^2 / cos. The square faces the room: seen edge-on, a float-rounded corner tilts its
// normal by ~0.005 rad at s = 1e-5, which moves a near-zero cosine by a large fraction.
// Measured: path -0.08% at s = 1e-5 (z = -1.3); with the area taken from the float world corners
// (before the area came from the edge vectors, shape.cpp) -0.19% (z = -3.2).
std::string smallRectangleScene(double halfSide) {
  const double radiance = 1e-6 / (halfSide * halfSide);
  std::ostringstream s;
  s.precision(17);
  s << "<shape type=\"rectangle\"><transform name=\"toWorld\"><scale value=\"" << halfSide
    << "\"/><rotate x=\"1\" angle=\"150\"/><translate y=\"2\" z=\"3.5\"/></transform>"
    << "<emitter type=\"area\"><rgb name=\"radiance\" value=\"" << radiance << "\"/></emitter></shape>";
  return roomWithLight(s.str());
}

class SmallRectangleLight : public ::testing::TestWithParam<std::string> {};

TEST_P(SmallRectangleLight, OfConstantPowerLightsTheRoomAlike) {
  expectSameLightingAtEverySize(GetParam(), "square", smallRectangleScene, 1e-3, {1e-2, 1e-4, 1e-5});
}

INSTANTIATE_TEST_SUITE_P(Integrators, ScaledScene, ::testing::Values("path", "bdpt", "pcbpt"));
INSTANTIATE_TEST_SUITE_P(Integrators, SmallRectangleLight, ::testing::Values("path", "bdpt", "pcbpt"));
INSTANTIATE_TEST_SUITE_P(Integrators, SmallSphereLight, ::testing::Values("path", "bdpt", "pcbpt"));

}  // namespace
