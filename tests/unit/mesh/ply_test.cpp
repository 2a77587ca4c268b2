// The ply shape: ascii and both binary byte orders, any scalar types, skipped elements and
// properties, uv aliases, polygon fans, errors.
#include "mesh_test_util.h"
#include <algorithm>

using namespace lp;
using namespace meshtest;

namespace {

// Five vertices in the z=0 plane: a unit quad and a triangle to its right.
const float X[5] = {0, 1, 1, 0, 2}, Y[5] = {0, 0, 1, 1, 0.5f}, U[5] = {0, 1, 1, 0, 1}, V[5] = {0.25f, 0.25f, 1, 1, 0.5f};

template <typename T>
void putBig(std::string& out, T value) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  std::reverse(raw, raw + sizeof(T));
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

std::string asciiPly() {
  std::string s =
      "ply\r\nformat ascii 1.0\r\ncomment with CRLF line ends\r\nelement vertex 5\r\n"
      "property float x\r\nproperty float y\r\nproperty float z\r\n"
      "property float nx\r\nproperty float ny\r\nproperty float nz\r\n"
      "property float u\r\nproperty float v\r\nelement face 2\r\n"
      "property list uchar int vertex_indices\r\nend_header\r\n";
  for (int i = 0; i < 5; ++i)
    s += std::to_string(X[i]) + " " + std::to_string(Y[i]) + " 0 0 0 3 " + std::to_string(U[i]) + " " + std::to_string(V[i]) + "\n";
  return s + "4 0 1 2 3\n3 1 4 2\n";
}

// Odd types, an unknown list on the vertices, an unknown element and an extra face property.
std::string binaryPly(bool bigEndian) {
  std::string s = std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 5\nproperty float x\nproperty double y\nproperty float z\n"
                  "property uchar red\nproperty list uchar float weights\nproperty float s\nproperty float t\n"
                  "element material 2\nproperty list ushort uchar name\nproperty int id\n"
                  "element face 2\nproperty uchar intensity\n" +
                  (bigEndian ? "property list int short vertex_indices\n" : "property list uint8 uint32 vertex_index\n") +
                  "end_header\n";
  auto f32 = [&](float v) { bigEndian ? putBig(s, v) : put(s, v); };
  for (int i = 0; i < 5; ++i) {
    f32(X[i]);
    bigEndian ? putBig(s, double(Y[i])) : put(s, double(Y[i]));
    f32(0.f);
    s += char(200);             // red
    s += char(2);               // two weights
    f32(0.5f), f32(0.5f);
    f32(U[i]), f32(V[i]);
  }
  for (int m = 0; m < 2; ++m) {
    bigEndian ? putBig<uint16_t>(s, 3) : put<uint16_t>(s, 3);
    s += "abc";
    bigEndian ? putBig<int32_t>(s, m) : put<int32_t>(s, m);
  }
  const std::vector<std::vector<int>> faces = {{0, 1, 2, 3}, {1, 4, 2}};
  for (const auto& face : faces) {
    s += char(7);  // intensity
    if (bigEndian) {
      putBig<int32_t>(s, int32_t(face.size()));
      for (int i : face) putBig<int16_t>(s, int16_t(i));
    } else {
      s += char(face.size());
      for (int i : face) put<uint32_t>(s, uint32_t(i));
    }
  }
  return s;
}

void expectTestMesh(const TriangleMesh& m, bool flipped) {
  ASSERT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
  ASSERT_EQ(m.uvs.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(m.positions[i], Point3(X[i], Y[i], 0)) << i;
    EXPECT_FLOAT_EQ(m.uvs[i].x, U[i]) << i;
    EXPECT_FLOAT_EQ(m.uvs[i].y, flipped ? 1.f - V[i] : V[i]) << i;
  }
  ASSERT_EQ(m.normals.size(), 5u);
  for (const Normal3& n : m.normals) EXPECT_NEAR(n.z, 1.f, 1e-6f);
}

std::shared_ptr<Shape> loadPly(const ScratchDir& dir, const std::string& bytes, Properties props = Properties("ply")) {
  props.setString("filename", dir.write("mesh.ply", bytes));
  return createShape("ply", props);
}

}  // namespace

TEST(PlyShape, AsciiWithNormalsAndUVs) {
  ScratchDir dir;
  const auto shape = loadPly(dir, asciiPly());
  expectTestMesh(meshOf(shape), false);
  EXPECT_FLOAT_EQ(shape->area(), 1.5f);
}

TEST(PlyShape, FlipTexCoordsIsOffByDefaultAndCanBeSet) {
  ScratchDir dir;
  Properties props = shapeProps("ply", dir.write("mesh.ply", asciiPly()));
  props.setBool("flipTexCoords", true);
  props.setBool("srgb", false);
  const auto shape = createShape("ply", props);
  expectTestMesh(meshOf(shape), true);
  EXPECT_TRUE(props.unreadKeys().empty());  // srgb is accepted on purpose
}

TEST(PlyShape, BinaryLittleEndianSkipsUnknownData) {
  ScratchDir dir;
  expectTestMesh(meshOf(loadPly(dir, binaryPly(false))), false);  // normals generated: +z
}

TEST(PlyShape, BinaryBigEndianWithShortIndices) {
  ScratchDir dir;
  expectTestMesh(meshOf(loadPly(dir, binaryPly(true))), false);
}

TEST(PlyShape, TextureAliases) {
  ScratchDir dir;
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property float texture_u\nproperty float texture_v\nelement face 1\nproperty list uchar uint vertex_indices\n"
      "end_header\n0 0 0 0.1 0.2\n1 0 0 0.3 0.4\n0 1 0 0.5 0.6\n3 0 1 2\n";
  const TriangleMesh m = meshOf(loadPly(dir, text));
  ASSERT_EQ(m.uvs.size(), 3u);
  EXPECT_FLOAT_EQ(m.uvs[2].x, 0.5f);
  EXPECT_FLOAT_EQ(m.uvs[2].y, 0.6f);
}

TEST(PlyShape, FaceNormalsDropNormals) {
  ScratchDir dir;
  Properties props("ply");
  props.setBool("faceNormals", true);
  EXPECT_TRUE(meshOf(loadPly(dir, asciiPly(), props)).normals.empty());
}

TEST(PlyShape, MalformedFilesAreLoadErrors) {
  ScratchDir dir;
  const std::string good = asciiPly();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"magic", "plx" + good.substr(3)},
      {"format", replaced("format ascii", "format binary_middle_endian")},
      {"no end_header", replaced("end_header", "end_headex")},
      {"unknown type", replaced("property float x", "property half x")},
      {"float list count", replaced("list uchar int", "list float int")},
      {"missing x", replaced("property float x", "property float w")},
      {"no index list", replaced("vertex_indices", "corners")},
      {"index out of range", replaced("3 1 4 2", "3 1 9 2")},
      {"negative index", replaced("3 1 4 2", "3 1 -4 2")},
      {"fractional index", replaced("3 1 4 2", "3 1 4.5 2")},
      {"not a number", replaced("3 1 4 2", "3 1 four 2")},
      {"no faces", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                   "end_header\n0 0 0\n"},
      {"unknown header line", replaced("comment", "remark")},
      {"empty", ""},
  };
  for (const auto& [name, bytes] : cases) {
    try {
      loadPly(dir, bytes);
      ADD_FAILURE() << name << ": expected a LoadError";
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find("mesh.ply"), std::string::npos) << name << ": " << e.what();
    }
  }
}
