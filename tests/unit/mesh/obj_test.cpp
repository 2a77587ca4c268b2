// The obj shape: triangulation, de-duplication, relative indices, uv flipping, normals, errors.
#include "mesh_test_util.h"

using namespace lp;
using namespace meshtest;

namespace {

const char* QuadObj =
    "# a unit quad in the xy plane with uvs and one normal\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0.25\nvt 1 0.25\nvt 1 1\nvt 0 1\n"
    "vn 0 0 2\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n";

std::shared_ptr<Shape> loadObjText(const ScratchDir& dir, const std::string& text, Properties props = Properties("obj")) {
  props.setString("filename", dir.write("mesh.obj", text));
  return createShape("obj", props);
}

}  // namespace

TEST(ObjShape, QuadBecomesTwoTrianglesWithFlippedUVs) {
  ScratchDir dir;
  const auto shape = loadObjText(dir, QuadObj);
  const TriangleMesh m = meshOf(shape);
  ASSERT_EQ(m.triangleCount(), 2u);
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.positions[2], Point3(1, 1, 0));
  ASSERT_EQ(m.uvs.size(), 4u);
  // flipTexCoords defaults to true for OBJ: v -> 1 - v.
  EXPECT_FLOAT_EQ(m.uvs[0].y, 0.75f);
  EXPECT_FLOAT_EQ(m.uvs[2].y, 0.f);
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_EQ(m.normals[3], Normal3(0, 0, 1));  // given normal, normalised by MeshShape
  EXPECT_FLOAT_EQ(shape->area(), 1.f);
}

TEST(ObjShape, FlipTexCoordsFalseKeepsV) {
  ScratchDir dir;
  Properties props("obj");
  props.setBool("flipTexCoords", false);
  const TriangleMesh m = meshOf(loadObjText(dir, QuadObj, props));
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_FLOAT_EQ(m.uvs[0].y, 0.25f);
  EXPECT_FLOAT_EQ(m.uvs[2].y, 1.f);
}

TEST(ObjShape, PolygonIsAFanAroundItsFirstCorner) {
  ScratchDir dir;
  const TriangleMesh& m =
      meshOf(loadObjText(dir, "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n"));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  EXPECT_TRUE(m.uvs.empty());
}

TEST(ObjShape, NegativeIndicesAreRelative) {
  ScratchDir dir;
  const TriangleMesh m = meshOf(loadObjText(dir,
                                             "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                             "v 0 0 5\nv 1 0 5\nv 0 1 5\nf -3 -2 -1\n"));
  ASSERT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.positions[m.indices[0]], Point3(0, 0, 0));
  EXPECT_EQ(m.positions[m.indices[2]], Point3(0, 1, 0));
  EXPECT_EQ(m.positions[m.indices[3]], Point3(0, 0, 5));
  EXPECT_EQ(m.positions.size(), 6u);  // the unused "v 9 9 9" is not a mesh vertex
}

TEST(ObjShape, VerticesAreSharedPerPositionNormalUVTriple) {
  ScratchDir dir;
  // Two triangles share positions 1 and 3; corner 3 has another uv in the second triangle.
  const TriangleMesh m = meshOf(loadObjText(dir,
                                             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                                             "f 1/1 2/2 3/3\nf 1/1 3/5 4/4\n"));
  EXPECT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.indices[0], m.indices[3]);
  EXPECT_NE(m.indices[2], m.indices[4]);
}

TEST(ObjShape, DegenerateTrianglesAreDropped) {
  ScratchDir dir;
  const auto shape = loadObjText(dir,
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
                                 "f 1 2 3\nf 1 1 2\nf 1 2 4\n");  // repeated corner; collinear corners
  EXPECT_EQ(meshOf(shape).triangleCount(), 1u);
  EXPECT_FLOAT_EQ(shape->area(), 0.5f);
}

TEST(ObjShape, GroupsAndObjectsFormOneMesh) {
  ScratchDir dir;
  const TriangleMesh m = meshOf(loadObjText(dir,
                                             "mtllib missing.mtl\no first\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                             "usemtl red\nf 1 2 3\ng second\nv 0 0 1\nv 1 0 1\nv 0 1 1\n"
                                             "usemtl blue\nf 4 5 6\n"));
  EXPECT_EQ(m.triangleCount(), 2u);
}

TEST(ObjShape, FaceNormalsDropVertexNormals) {
  ScratchDir dir;
  Properties props("obj");
  props.setBool("faceNormals", true);
  EXPECT_TRUE(meshOf(loadObjText(dir, QuadObj, props)).normals.empty());
}

TEST(ObjShape, MissingNormalsAreGeneratedAngleWeighted) {
  ScratchDir dir;
  // An open box corner at the origin: the floor is split into two 45-degree triangles, the two
  // walls are one 90-degree triangle each. Angle weighting gives (1,1,1)/sqrt(3) at the origin;
  // counting faces would give (1,1,2)/sqrt(6).
  const TriangleMesh m = meshOf(loadObjText(dir,
                                             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
                                             "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n"));
  ASSERT_EQ(m.normals.size(), 5u);
  const float s = 1.f / std::sqrt(3.f);
  EXPECT_NEAR(m.normals[0].x, s, 1e-6f);
  EXPECT_NEAR(m.normals[0].y, s, 1e-6f);
  EXPECT_NEAR(m.normals[0].z, s, 1e-6f);
  // Vertex (1,0,0): 90 degrees of the floor (+z) and 45 degrees of the wall y=0 (+y).
  EXPECT_NEAR(m.normals[1].x, 0.f, 1e-6f);
  EXPECT_NEAR(m.normals[1].y, 1.f / std::sqrt(5.f), 1e-6f);
  EXPECT_NEAR(m.normals[1].z, 2.f / std::sqrt(5.f), 1e-6f);
}

TEST(ObjShape, FlipNormalsFlipsShadingAndGeometricNormals) {
  ScratchDir dir;
  Properties props("obj");
  props.setBool("flipNormals", true);
  const auto shape = loadObjText(dir, QuadObj, props);
  SurfaceInteraction si;
  Ray ray;
  ray.o = Point3(0.5f, 0.25f, 1.f);
  ray.d = Vec3(0, 0, -1);
  shape->fillInteraction(ray, 1.f, 0, Point2(0.25f, 0.25f), si);
  EXPECT_FLOAT_EQ(si.ng.z, -1.f);
  EXPECT_FLOAT_EQ(si.shading.n.z, -1.f);
}

TEST(ObjShape, PartialNormalsAreReplacedByGeneratedOnes) {
  ScratchDir dir;
  const TriangleMesh m = meshOf(loadObjText(dir,
                                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 1 0 0\n"
                                             "f 1//1 2//1 3//1\nf 2 4 3\n"));
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Normal3& n : m.normals) EXPECT_NEAR(n.z, 1.f, 1e-6f);
}

TEST(ObjShape, ErrorsNameTheFileAndTheSceneLine) {
  ScratchDir dir;
  dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  const SourceLocation where{dir.file("scene.xml"), 12, 5};
  Properties props("obj");
  props.setString("filename", "bad.obj", where);  // relative to the scene file
  try {
    createShape("obj", props);
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 12);
    EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vertex 7"), std::string::npos) << e.what();
  }
}

TEST(ObjShape, UnreadableInputIsALoadError) {
  ScratchDir dir;
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.file("absent.obj"))), LoadError);
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"))),
               LoadError);
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.write("empty.obj", ""))), LoadError);
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.write("nofaces.obj", "v 0 0 0\nv 1 0 0\n"))), LoadError);
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.write("badvt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n"))),
               LoadError);
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.write("before.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"))),
               LoadError);
  EXPECT_THROW(createShape("obj", shapeProps("obj", dir.write("inf.obj", "v 0 0 1e999\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"))),
               LoadError);
}
