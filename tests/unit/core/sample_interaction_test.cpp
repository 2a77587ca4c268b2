// A sampled surface point must carry what a ray hitting it gets: the same uv, geometric
// normal and shading frame. Emitters read their radiance texture at the sampled point's uv
// (next-event estimation, light paths), cameras at the hit's, so any difference makes a textured
// light look different to the two. For every shape: sample a point, shoot a ray at it from just
// off the surface, complete the hit as a render does, and compare with Shape::interactionAt().
//
// Broken variants rejected: the disk storing its uv (r, phi / 2 pi) as the sample's parameters
// instead of the object-space point intersect() reports (both disk cases failed: "position:
// sample (0.545, 0.324, -0.234), interactionAt (0.582, 0.289, -0.254)"); the mesh storing the
// weights of p0 and p1 while Embree's parameters weigh p1 and p2 (all four mesh cases failed the
// same way). The emitter-level consequence, against the code before interactionAt() existed:
// textured_light_samples_test.cpp.
#include "common/shape_hits.h"
#include "core/math/rng.h"
#include "core/plugin/plugin.h"
#include <gtest/gtest.h>
#include <sstream>

namespace {

using lp::Point2;
using lp::Point3;
using lp::Transform;
using lp::Vec3;

std::shared_ptr<lp::Shape> makeShape(const std::string& type, const Transform& toWorld, float radius = 0.f,
                                     bool flip = false) {
  lp::Properties p(type);
  p.setTransform("toWorld", toWorld);
  if (radius > 0.f) p.setFloat("radius", radius);
  if (flip) p.setBool("flipNormals", true);
  return std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, type, p));
}

// A bent strip of three unequal triangles with smooth vertex normals; `withUvs` false leaves
// the uvs out, so the hit uses the per-triangle default (0,0), (1,0), (1,1).
std::shared_ptr<lp::Shape> bentStrip(bool withUvs) {
  lp::TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0.2f}, {0.1f, 1, 0}, {1.4f, 1.3f, 0.6f}, {0.3f, 2.5f, 0.1f}};
  m.normals = {{0, -0.2f, 1}, {-0.2f, 0, 1}, {0, 0, 1}, {-0.4f, 0.1f, 1}, {0.1f, 0.3f, 1}};
  for (auto& n : m.normals) n = glm::normalize(n);
  if (withUvs) m.uvs = {{0, 0}, {0.5f, 0.1f}, {0.1f, 0.4f}, {0.7f, 0.6f}, {0.2f, 1}};
  m.indices = {0, 1, 2, 1, 3, 2, 2, 3, 4};
  lp::Properties p("mesh");
  p.setTransform("toWorld", Transform::translate(Vec3(0.3f, -0.2f, 0.5f)) * Transform::rotate(Vec3(1, 2, 0), 40.f));
  return std::make_shared<lp::MeshShape>(p, m, "mesh");
}

struct Case {
  std::string name;
  std::shared_ptr<lp::Shape> shape;
  bool periodicU, periodicV;  // an angle coordinate: 0 and 1 are the same seam
};

std::vector<Case> cases() {
  const Transform tilt = Transform::translate(Vec3(0.2f, 0.1f, -0.3f)) * Transform::rotate(Vec3(1, 0, 1), 35.f);
  return {
      {"rectangle", makeShape("rectangle", tilt * Transform::scale(Vec3(0.5f, 0.25f, 1.f))), false, false},
      {"cube", makeShape("cube", tilt * Transform::scale(Vec3(0.5f, 0.3f, 0.7f))), false, false},
      {"sphere", makeShape("sphere", Transform::translate(Vec3(0.f, 0.3f, 0.f)), 0.6f), true, false},
      {"sphere (flipNormals)", makeShape("sphere", Transform::translate(Vec3(1.f, 0.f, 0.f)), 0.4f, true), true, false},
      {"disk", makeShape("disk", tilt * Transform::scale(Vec3(0.7f, 0.4f, 1.f))), false, true},
      {"disk (flipNormals)", makeShape("disk", tilt, 0.f, true), false, true},
      {"mesh with uvs and vertex normals", bentStrip(true), false, false},
      {"mesh without uvs", bentStrip(false), false, false},
  };
}

float coordinateGap(float a, float b, bool periodic) {
  const float d = std::abs(a - b);
  return periodic ? std::min(d, 1.f - d) : d;
}

std::string str(const Vec3& v) {
  std::ostringstream os;
  os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return os.str();
}

TEST(SampleInteraction, SampledPointsCarryTheUvNormalAndFrameOfARayHit) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const lptest::ShapeUnderTest shape(c.shape);
    lp::PCG32 rng(3, 8);
    int compared = 0, failures = 0;
    for (int i = 0; i < 500 && failures < 5; ++i) {
      lp::PositionSample ps;
      c.shape->samplePosition({rng.nextFloat(), rng.nextFloat()}, ps);
      lp::SurfaceInteraction sampled, hit;
      c.shape->interactionAt(ps, sampled);
      // From just off the surface on the normal's side, straight at the point.
      if (!shape.hit(lp::Ray{ps.p + 1e-3f * ps.n, -ps.n, 0.f, 1.f}, hit)) {
        ADD_FAILURE() << "no hit at the sampled point " << str(ps.p);
        ++failures;
        continue;
      }
      ++compared;
      std::ostringstream problem;
      if (glm::length(sampled.p - ps.p) > 1e-5f || glm::length(hit.p - ps.p) > 1e-5f)
        problem << "position: sample " << str(ps.p) << ", interactionAt " << str(sampled.p) << ", hit " << str(hit.p);
      else if (coordinateGap(sampled.uv.x, hit.uv.x, c.periodicU) > 1e-4f ||
               coordinateGap(sampled.uv.y, hit.uv.y, c.periodicV) > 1e-4f)
        problem << "uv (" << sampled.uv.x << ", " << sampled.uv.y << ") vs hit (" << hit.uv.x << ", " << hit.uv.y << ")";
      else if (glm::length(ps.n - hit.ng) > 1e-5f || glm::length(sampled.ng - hit.ng) > 1e-5f)
        problem << "geometric normal " << str(ps.n) << " vs hit " << str(hit.ng);
      else if (glm::length(sampled.shading.n - hit.shading.n) > 1e-4f || glm::length(sampled.shading.s - hit.shading.s) > 1e-3f)
        problem << "shading frame n " << str(sampled.shading.n) << " s " << str(sampled.shading.s) << " vs hit n "
                << str(hit.shading.n) << " s " << str(hit.shading.s);
      if (!problem.str().empty()) {
        ADD_FAILURE() << problem.str();
        ++failures;
      }
    }
    EXPECT_EQ(compared, 500);
  }
}

}  // namespace
