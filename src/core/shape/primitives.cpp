// `rectangle` and `cube`: Mitsuba's unit primitives, stored as exact triangle meshes.
#include "core/plugin/builtin.h"
#include "core/shape/shape.h"

namespace lp {
namespace {

// [-1,1]^2 in the xy plane, normal +z, uv (0,0) at (-1,-1).
TriangleMesh unitRectangle() {
  TriangleMesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// [-1,1]^3 with outward normals; each face has its own four vertices and uvs.
TriangleMesh unitCube() {
  TriangleMesh m;
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& n : normals) {
    Vec3 s, t;
    // Tangents with s x t = n so that the face winding is counter-clockwise seen from outside.
    if (std::abs(n.x) > 0.f) s = Vec3(0, n.x, 0);
    else if (std::abs(n.y) > 0.f) s = Vec3(0, 0, n.y);
    else s = Vec3(n.z, 0, 0);
    t = glm::cross(n, s);
    const uint32_t base = uint32_t(m.positions.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      m.positions.push_back(n + c[0] * s + c[1] * t);
      m.normals.push_back(n);
      m.uvs.push_back(Point2(0.5f * (c[0] + 1.f), 0.5f * (c[1] + 1.f)));
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  }
  return m;
}

class RectangleShape final : public MeshShape {
 public:
  explicit RectangleShape(const Properties& props) : MeshShape(props, unitRectangle(), "rectangle") {}
};

class CubeShape final : public MeshShape {
 public:
  explicit CubeShape(const Properties& props) : MeshShape(props, unitCube(), "cube") {}
};

}  // namespace

LP_REGISTER_BUILTIN(Shape, "rectangle", RectangleShape, "The square [-1,1]^2 in the xy plane, normal +z.\n- toWorld (transform, identity)\n- flipNormals (boolean, false)\n- (bsdf child, diffuse 0.5), (emitter child)");
LP_REGISTER_BUILTIN(Shape, "cube", CubeShape, "The cube [-1,1]^3 with outward normals.\n- toWorld (transform, identity)\n- flipNormals (boolean, false)\n- (bsdf child, diffuse 0.5), (emitter child)");

}  // namespace lp
