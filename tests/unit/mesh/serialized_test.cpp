// The serialized shape: versions 3 and 4, float and double data, optional arrays, the
// face-normal flag, shapeIndex through the end-of-file table, errors.
#include "mesh_test_util.h"

using namespace lp;
using namespace meshtest;

namespace {

// A unit quad at height z, with normals, uvs and colours as asked.
SerializedMesh quad(float z, bool normals, bool uvs, bool colors = false) {
  SerializedMesh m;
  m.positions = {0, 0, z, 1, 0, z, 1, 1, z, 0, 1, z};
  if (normals) m.normals = {0, 0, 2, 0, 0, 2, 0, 0, 2, 0, 0, 2};
  if (uvs) m.uvs = {0, 0.25, 1, 0.25, 1, 1, 0, 1};
  if (colors) m.colors = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A single triangle scaled by s.
SerializedMesh triangle(float s) {
  SerializedMesh m;
  m.positions = {0, 0, 0, s, 0, 0, 0, s, 0};
  m.indices = {0, 1, 2};
  return m;
}

std::shared_ptr<Shape> load(const ScratchDir& dir, const std::string& bytes, Properties props = Properties("serialized")) {
  props.setString("filename", dir.write("mesh.serialized", bytes));
  return createShape("serialized", props);
}

}  // namespace

TEST(SerializedShape, Version4WithNormalsAndUVs) {
  ScratchDir dir;
  const auto shape = load(dir, serializedFile({quad(0.5f, true, true)}));
  const TriangleMesh m = meshOf(shape);
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.positions[2], Point3(1, 1, 0.5f));
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_EQ(m.normals[1], Normal3(0, 0, 1));
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_FLOAT_EQ(m.uvs[0].y, 0.25f);  // serialized files are not flipped
  EXPECT_FLOAT_EQ(shape->area(), 1.f);
}

TEST(SerializedShape, Version3DoublePrecisionGeneratesNormals) {
  ScratchDir dir;
  SerializedMesh m = quad(-2.f, false, false);
  m.doublePrecision = true;
  m.positions[0] = 1e-9;  // survives only as a double-to-float conversion, not as garbage
  const TriangleMesh mesh = meshOf(load(dir, serializedFile({m}, 3)));
  ASSERT_EQ(mesh.positions.size(), 4u);
  EXPECT_FLOAT_EQ(mesh.positions[0].x, 1e-9f);
  EXPECT_FLOAT_EQ(mesh.positions[3].z, -2.f);
  ASSERT_EQ(mesh.normals.size(), 4u);
  for (const Normal3& n : mesh.normals) EXPECT_NEAR(n.z, 1.f, 1e-6f);
  EXPECT_TRUE(mesh.uvs.empty());
}

TEST(SerializedShape, ColoursAreSkipped) {
  ScratchDir dir;
  const TriangleMesh m = meshOf(load(dir, serializedFile({quad(0.f, true, true, true)})));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_FLOAT_EQ(m.uvs[3].y, 1.f);
}

TEST(SerializedShape, FaceNormalFlagDropsNormals) {
  ScratchDir dir;
  SerializedMesh m = quad(0.f, true, false);
  m.extraFlags = 0x0010;
  EXPECT_TRUE(meshOf(load(dir, serializedFile({m}))).normals.empty());
}

TEST(SerializedShape, ShapeIndexPicksTheMeshInBothVersions) {
  for (uint16_t version : {uint16_t(3), uint16_t(4)}) {
    ScratchDir dir;
    const std::string bytes = serializedFile({triangle(1.f), quad(3.f, true, false), triangle(4.f)}, version);
    const float expectedArea[3] = {0.5f, 1.f, 8.f};
    for (int index = 0; index < 3; ++index) {
      Properties props("serialized");
      props.setInt("shapeIndex", index);
      const auto shape = load(dir, bytes, props);
      EXPECT_FLOAT_EQ(shape->area(), expectedArea[index]) << "version " << version << ", shape " << index;
    }
    Properties outOfRange("serialized");
    outOfRange.setInt("shapeIndex", 3);
    try {
      load(dir, bytes, outOfRange);
      ADD_FAILURE() << "expected a LoadError";
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
    Properties negative("serialized");
    negative.setInt("shapeIndex", -1);
    EXPECT_THROW(load(dir, bytes, negative), LoadError);
  }
}

TEST(SerializedShape, MalformedFilesAreLoadErrors) {
  ScratchDir dir;
  const std::string good = serializedFile({quad(0.f, true, true)});
  std::string badMagic = good, badVersion = good, corrupt = good, badIndex;
  badMagic[0] = 0x1D;
  badVersion[2] = 5;
  corrupt[good.size() / 2] = char(corrupt[good.size() / 2] ^ 0x5A);
  SerializedMesh outOfRange = quad(0.f, false, false);
  outOfRange.indices[4] = 4;
  badIndex = serializedFile({outOfRange});
  SerializedMesh empty;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"magic", badMagic}, {"version", badVersion}, {"corrupt", corrupt},
      {"index", badIndex}, {"empty mesh", serializedFile({empty})}, {"short", "\x1C"}};
  for (const auto& [name, bytes] : cases) {
    try {
      load(dir, bytes);
      ADD_FAILURE() << name << ": expected a LoadError";
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find("mesh.serialized"), std::string::npos) << name << ": " << e.what();
    }
  }
}
