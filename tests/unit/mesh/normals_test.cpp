// Vertex-normal policy shared by the mesh loaders: maxSmoothAngle creases, world-space
// generation under toWorld, smoothing across uv seams.
#include "core/shape/mesh_util.h"
#include "mesh_test_util.h"
#include <cmath>
#include <sstream>

using namespace lp;
using namespace meshtest;

namespace {

// A roof: two unit-wide slopes meeting at a ridge along y; their normals are 90 degrees apart.
const char* RoofObj =
    "v -1 0 0\nv 0 0 1\nv 1 0 0\nv -1 1 0\nv 0 1 1\nv 1 1 0\n"
    "f 1 2 5 4\nf 2 3 6 5\n";

std::shared_ptr<Shape> loadText(const ScratchDir& dir, const std::string& text, Properties props) {
  props.setString("filename", dir.write("mesh.obj", text));
  return createShape("obj", props);
}

Normal3 faceNormal(const TriangleMesh& m, size_t t) {
  const Point3 &a = m.positions[m.indices[3 * t]], &b = m.positions[m.indices[3 * t + 1]], &c = m.positions[m.indices[3 * t + 2]];
  return glm::normalize(glm::cross(b - a, c - a));
}

// A low cone: apex above a ring of 8 points; adjacent faces bend by about 9.3 degrees, opposite
// faces by about 24.4 degrees.
std::string coneObj() {
  std::ostringstream os;
  os << "v 0 0 0.2\n";
  for (int i = 0; i < 8; ++i) os << "v " << std::cos(i * Pi / 4) << " " << std::sin(i * Pi / 4) << " 0\n";
  for (int i = 0; i < 8; ++i) os << "f 1 " << 2 + i << " " << 2 + (i + 1) % 8 << "\n";
  return os.str();
}

}  // namespace

TEST(MeshNormals, WithoutCreaseAngleTheRidgeIsSmooth) {
  ScratchDir dir;
  const TriangleMesh m = meshOf(loadText(dir, RoofObj, Properties("obj")));
  ASSERT_EQ(m.positions.size(), 6u);
  EXPECT_NEAR(m.normals[1].z, 1.f, 1e-6f);  // ridge vertex (0,0,1)
  EXPECT_NEAR(m.normals[1].x, 0.f, 1e-6f);
}

TEST(MeshNormals, SmallCreaseAngleSplitsTheRidge) {
  ScratchDir dir;
  Properties props("obj");
  props.setFloat("maxSmoothAngle", 30.0);
  const TriangleMesh m = meshOf(loadText(dir, RoofObj, props));
  EXPECT_EQ(m.positions.size(), 8u);
  for (size_t t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Normal3 n = m.normals[m.indices[3 * t + k]], f = faceNormal(m, t);
      EXPECT_NEAR(glm::dot(n, f), 1.f, 1e-6f) << "triangle " << t;
    }
}

TEST(MeshNormals, LargeCreaseAngleKeepsTheRidgeSmoothAndIgnoresFileNormals) {
  ScratchDir dir;
  Properties props("obj");
  props.setFloat("maxSmoothAngle", 100.0);
  // The file's normals all point along +x; maxSmoothAngle discards them (Mitsuba 0.6).
  std::string text = std::string(RoofObj);
  text = "vn 1 0 0\n" + text.substr(0, text.find("f ")) + "f 1//1 2//1 5//1 4//1\nf 2//1 3//1 6//1 5//1\n";
  const TriangleMesh m = meshOf(loadText(dir, text, props));
  EXPECT_EQ(m.positions.size(), 6u);
  EXPECT_NEAR(m.normals[1].z, 1.f, 1e-6f);
  EXPECT_NEAR(m.normals[0].x, -std::sqrt(0.5f), 1e-6f);
}

TEST(MeshNormals, CreaseGroupsAreTransitiveAcrossEdges) {
  ScratchDir dir;
  Properties joined("obj"), split("obj");
  joined.setFloat("maxSmoothAngle", 10.0);  // adjacent faces (9.3 degrees) join, so all join
  split.setFloat("maxSmoothAngle", 5.0);    // no two faces join
  const TriangleMesh a = meshOf(loadText(dir, coneObj(), joined));
  EXPECT_EQ(a.positions.size(), 9u);
  EXPECT_NEAR(a.normals[0].z, 1.f, 1e-6f);
  const TriangleMesh b = meshOf(loadText(dir, coneObj(), split));
  EXPECT_EQ(b.positions.size(), 24u);  // apex x 8, ring vertex x 2
}

TEST(MeshNormals, CreaseAngleConflictsWithFaceNormals) {
  ScratchDir dir;
  Properties props("obj");
  props.setFloat("maxSmoothAngle", 30.0);
  props.setBool("faceNormals", true);
  EXPECT_THROW(loadText(dir, RoofObj, props), LoadError);
  Properties negative("obj");
  negative.setFloat("maxSmoothAngle", -1.0);
  EXPECT_THROW(loadText(dir, RoofObj, negative), LoadError);
}

TEST(MeshNormals, GeneratedInWorldSpaceUnderNonUniformScale) {
  ScratchDir dir;
  // The cone stretched 3x along z by toWorld must get the normals of the stretched cone.
  Properties scaled("obj");
  scaled.setTransform("toWorld", Transform::scale(Vec3(1, 1, 3)));
  const TriangleMesh a = meshOf(loadText(dir, coneObj(), scaled));
  std::ostringstream stretched;
  stretched << "v 0 0 0.6\n";
  for (int i = 0; i < 8; ++i) stretched << "v " << std::cos(i * Pi / 4) << " " << std::sin(i * Pi / 4) << " 0\n";
  for (int i = 0; i < 8; ++i) stretched << "f 1 " << 2 + i << " " << 2 + (i + 1) % 8 << "\n";
  ScratchDir dir2;
  const TriangleMesh b = meshOf(loadText(dir2, stretched.str(), Properties("obj")));
  ASSERT_EQ(a.normals.size(), b.normals.size());
  for (size_t i = 0; i < a.normals.size(); ++i) {
    EXPECT_NEAR(a.normals[i].x, b.normals[i].x, 1e-5f) << i;
    EXPECT_NEAR(a.normals[i].y, b.normals[i].y, 1e-5f) << i;
    EXPECT_NEAR(a.normals[i].z, b.normals[i].z, 1e-5f) << i;
  }
}

TEST(MeshNormals, MirroringTransformKeepsShadingNormalsOnTheGeometricSide) {
  ScratchDir dir;
  Properties props("obj");
  props.setTransform("toWorld", Transform::scale(Vec3(-1, 1, 1)));
  const TriangleMesh m = meshOf(loadText(dir, coneObj(), props));
  for (size_t t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_GT(glm::dot(m.normals[m.indices[3 * t + k]], faceNormal(m, t)), 0.9f);
}

TEST(MeshNormals, UVSeamsDoNotBreakSmoothing) {
  ScratchDir dir;
  // The roof with different uvs on each side of the ridge: the ridge vertices are split for
  // their uvs, but both copies get the same smooth normal.
  const std::string text =
      "v -1 0 0\nv 0 0 1\nv 1 0 0\nv -1 1 0\nv 0 1 1\nv 1 1 0\nvt 0 0\nvt 1 1\n"
      "f 1/1 2/1 5/1 4/1\nf 2/2 3/2 6/2 5/2\n";
  const TriangleMesh m = meshOf(loadText(dir, text, Properties("obj")));
  EXPECT_EQ(m.positions.size(), 8u);
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (m.positions[i].z == 1.f) {
      EXPECT_NEAR(m.normals[i].z, 1.f, 1e-6f) << i;
    }
}

TEST(MeshNormals, DropDegenerateTrianglesCountsWhatItRemoves) {
  TriangleMesh m;
  m.positions = {Point3(0, 0, 0), Point3(1, 0, 0), Point3(0, 1, 0), Point3(3, 0, 0)};
  m.indices = {0, 1, 2, 0, 0, 1, 0, 1, 3, 2, 1, 0};
  EXPECT_EQ(dropDegenerateTriangles(m), 2u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 0}));
}
