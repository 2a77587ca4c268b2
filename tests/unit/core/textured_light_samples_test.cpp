// A textured area light must give a sampled point the radiance that a ray hitting that point
// sees. Three ways reach a light without hitting it, and each is compared with the hit:
// next-event estimation (sampleDirect), emitted rays (sampleRay) and the first vertex of a
// bidirectional light path (whose Le is evaluated again when it is connected). The radiance is
// a fine checkerboard (0 or 20), so a wrong uv shows as the wrong cell in about half the samples.
//
// Before the fix (the area emitter read the sample's own uv: (0, 0) on the sphere, the
// object-space point on the disk, (0, 0) on a mesh without uvs; and a light path's first vertex
// had uv (0, 0) on every shape) this printed, of 2000 samples, sampleDirect / sampleRay
// disagreeing with the hit: sphere 969 / 959, disk 973 / 1012, mesh without uvs 1054 / 1019,
// rectangle 0 / 0; light-path vertices: sphere and mesh without uvs none started (every sample
// read the black cell), disk 488 of 969 and rectangle 980 of 980 disagreeing.
#include "common/scratch.h"
#include "core/bidir/walk.h"
#include "core/emitter/emitter.h"
#include "core/math/rng.h"
#include "core/scene/builder.h"
#include "core/scene/scene.h"
#include "core/xml/xml.h"
#include <gtest/gtest.h>
#include <cstdio>

namespace {

using namespace lp;

// One light shape (normal +z for the flat ones) in an otherwise empty scene.
std::shared_ptr<Scene> lightScene(const std::string& shapeXml) {
  const std::string xml = R"(<scene version="0.6.0">
  <integrator type="path"/>
  <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
  )" + shapeXml + R"(
</scene>)";
  return buildScene(parseSceneString(xml, "textured-light.xml"));
}

const char* kCheckerLight = R"(<bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    <emitter type="area"><texture type="checkerboard" name="radiance"><rgb name="color0" value="0"/>
      <rgb name="color1" value="20"/><float name="uscale" value="4"/><float name="vscale" value="4"/></texture></emitter>)";

// The radiance a ray arriving along -n at p sees, leaving towards w; black if the ray misses.
Spectrum radianceOfHit(const Scene& scene, const Point3& p, const Normal3& n, const Vec3& w) {
  SurfaceInteraction si;
  if (!scene.intersect(Ray{p + 1e-3f * n, -n, 0.f, 1.f}, si)) return Spectrum(-1.f);
  return si.shape->emitter()->eval(si, w);
}

bool same(const Spectrum& a, const Spectrum& b) { return glm::length(a - b) <= 1e-3f * (1.f + glm::length(b)); }

struct Disagreements {
  int direct = 0, ray = 0, lightPath = 0;
  int lightPathsStarted = 0;  // a sample on a black cell starts none (zero weight)
};

Disagreements countDisagreements(const Scene& scene, const Point3& ref) {
  const Emitter& e = *scene.emitters().at(0);
  Disagreements d;
  PCG32 rng(4, 2);
  for (int i = 0; i < 2000; ++i) {
    EmitterDirectSample ds;
    const Spectrum value = e.sampleDirect(ref, Point2(rng.nextFloat(), rng.nextFloat()), ds);
    EXPECT_GT(ds.pdf, 0.f);
    d.direct += !same(value * ds.pdf, radianceOfHit(scene, ds.p, ds.n, -ds.d));

    EmitterRaySample rs;
    const Spectrum weight = e.sampleRay(Point2(rng.nextFloat(), rng.nextFloat()), Point2(rng.nextFloat(), rng.nextFloat()), rs);
    const float cosine = glm::dot(rs.n, rs.ray.d);
    if (cosine > 1e-3f)  // Le = weight * pdfPos * pdfDir / cos
      d.ray += !same(weight * (rs.pdfPos * rs.pdfDir / cosine), radianceOfHit(scene, rs.ray.o, rs.n, rs.ray.d));
  }
  // The light path's first vertex, as bdpt stores it; its Le is evaluated towards the normal.
  std::unique_ptr<Sampler> sampler = scene.sensor().sampler().clone();
  bidir::PathVertex y[2];
  for (uint32_t i = 0; i < 2000; ++i) {
    sampler->startPixelSample(Vec2i(0, 0), i);
    if (bidir::traceEmitterPath(scene, *sampler, bidir::WalkLimits{1, 5}, y) < 1) continue;
    ++d.lightPathsStarted;
    const Vec3 w = y[0].ng();
    d.lightPath += !same(y[0].emitter->eval(y[0].si, w), radianceOfHit(scene, y[0].p(), y[0].ng(), w));
  }
  return d;
}

void expectAgreement(const std::string& what, const Scene& scene, const Point3& ref) {
  const Disagreements d = countDisagreements(scene, ref);
  std::printf("  %s: of 2000 samples, sampleDirect %d, sampleRay %d disagree with the hit; %d light paths started, "
              "%d of their first vertices disagree\n",
              what.c_str(), d.direct, d.ray, d.lightPathsStarted, d.lightPath);
  EXPECT_EQ(d.direct, 0) << what;
  EXPECT_EQ(d.ray, 0) << what;
  EXPECT_EQ(d.lightPath, 0) << what;
  // Half the light is on bright cells: about 1000 paths start, so the check above means something.
  EXPECT_GT(d.lightPathsStarted, 800) << what;
}

TEST(TexturedLightSamples, SphereSamplesSeeTheTexelARayHitSees) {
  auto scene = lightScene(R"(<shape type="sphere"><float name="radius" value="0.4"/>)" + std::string(kCheckerLight) + "</shape>");
  expectAgreement("sphere", *scene, Point3(0.3f, 1.5f, 0.9f));
}

TEST(TexturedLightSamples, DiskSamplesSeeTheTexelARayHitSees) {
  auto scene = lightScene(R"(<shape type="disk"><transform name="toWorld"><scale x="0.8" y="0.5"/><rotate z="1" angle="20"/></transform>)" +
                          std::string(kCheckerLight) + "</shape>");
  expectAgreement("disk", *scene, Point3(0.2f, 0.1f, 1.5f));
}

TEST(TexturedLightSamples, MeshSamplesSeeTheTexelARayHitSees) {
  auto rect = lightScene(R"(<shape type="rectangle">)" + std::string(kCheckerLight) + "</shape>");
  expectAgreement("rectangle (a mesh with uvs)", *rect, Point3(0.2f, 0.1f, 1.5f));
  // Without uvs a hit interpolates the default (0,0), (1,0), (1,1) over each triangle.
  lptest::ScratchDir dir("textured-light");
  const std::string obj = dir.write("quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0.2 1.6 0\nf 1 2 3\nf 1 3 4\nf 4 3 5\n");
  auto mesh = lightScene(R"(<shape type="obj"><string name="filename" value=")" + obj + "\"/>" + kCheckerLight + "</shape>");
  expectAgreement("mesh without uvs", *mesh, Point3(0.2f, 0.1f, 1.5f));
}

}  // namespace
