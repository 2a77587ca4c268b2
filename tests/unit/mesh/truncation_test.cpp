// Fuzz-like robustness: every mesh file cut short at many offsets must give a LoadError (or,
// for OBJ, whose every prefix may be a valid file, a LoadError or a mesh), never a crash; files
// with random bytes overwritten must load or fail with a LoadError.
#include "mesh_test_util.h"
#include <random>

using namespace lp;
using namespace meshtest;

namespace {

// Loads `bytes` cut to each length in [0, upTo) and counts the outcomes.
struct Outcomes {
  size_t loadErrors = 0, loaded = 0;
};

Outcomes loadTruncated(const std::string& type, const std::string& bytes, size_t upTo, Properties props) {
  ScratchDir dir;
  Outcomes outcomes;
  const std::string path = dir.file("cut." + type);
  props.setString("filename", path);
  for (size_t length = 0; length < upTo; ++length) {
    dir.write("cut." + type, bytes.substr(0, length));
    try {
      createShape(type, props);
      ++outcomes.loaded;
    } catch (const LoadError&) {
      ++outcomes.loadErrors;
    }
  }
  return outcomes;
}

std::string roofObj() {
  return "# roof\nv -1 0 0\nv 0 0 1\nv 1 0 0\nv -1 1 0\nv 0 1 1\nv 1 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\n"
         "f 1/1/1 2/1/1 5/2/1 4/2/1\nf 2/1/1 3/1/1 6/2/1 5/2/1\n";
}

std::string asciiPly() {
  return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "property float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n4 0 1 2 3\n";
}

std::string binaryPly() {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nelement face 2\n"
      "property list uchar uint vertex_indices\nend_header\n";
  const float p[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& v : p) {
    for (float c : {v[0], v[1], 0.f, 0.f, 0.f, 1.f}) put<float>(s, c);
  }
  for (const auto& face : {std::vector<uint32_t>{0, 1, 2}, std::vector<uint32_t>{0, 2, 3}}) {
    s += char(3);
    for (uint32_t i : face) put<uint32_t>(s, i);
  }
  return s;
}

SerializedMesh serializedQuad(float z) {
  SerializedMesh m;
  m.positions = {0, 0, z, 1, 0, z, 1, 1, z, 0, 1, z};
  m.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  m.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

}  // namespace

TEST(MeshTruncation, AsciiPlyCutAnywhereBeforeTheLastDigitFails) {
  const std::string bytes = asciiPly();
  // The last index is one digit followed by "\n": every shorter prefix lacks data.
  const Outcomes o = loadTruncated("ply", bytes, bytes.size() - 1, Properties("ply"));
  EXPECT_EQ(o.loaded, 0u);
  EXPECT_EQ(o.loadErrors, bytes.size() - 1);
}

TEST(MeshTruncation, BinaryPlyCutAnywhereFails) {
  const std::string bytes = binaryPly();
  const Outcomes o = loadTruncated("ply", bytes, bytes.size(), Properties("ply"));
  EXPECT_EQ(o.loaded, 0u);
  EXPECT_EQ(o.loadErrors, bytes.size());
}

TEST(MeshTruncation, SerializedFirstMeshCutAnywhereInItsDataFails) {
  for (uint16_t version : {uint16_t(3), uint16_t(4)}) {
    const std::string bytes = serializedFile({serializedQuad(0.f)}, version);
    // The first mesh is read without the table at the end (12 or 8 bytes), as Mitsuba does.
    const size_t table = version == 4 ? 12 : 8;
    const Outcomes o = loadTruncated("serialized", bytes, bytes.size() - table, Properties("serialized"));
    EXPECT_EQ(o.loaded, 0u) << "version " << version;
  }
}

TEST(MeshTruncation, SerializedLaterMeshCutAnywhereFails) {
  for (uint16_t version : {uint16_t(3), uint16_t(4)}) {
    const std::string bytes = serializedFile({serializedQuad(0.f), serializedQuad(1.f), serializedQuad(2.f)}, version);
    Properties props("serialized");
    props.setInt("shapeIndex", 2);
    const Outcomes o = loadTruncated("serialized", bytes, bytes.size(), props);
    EXPECT_EQ(o.loaded, 0u) << "version " << version;
  }
}

TEST(MeshTruncation, ObjPrefixesLoadOrFailCleanly) {
  const std::string bytes = roofObj();
  const Outcomes o = loadTruncated("obj", bytes, bytes.size() + 1, Properties("obj"));
  EXPECT_EQ(o.loaded + o.loadErrors, bytes.size() + 1);
  // Until the first face is complete there is nothing to load.
  EXPECT_GE(o.loadErrors, bytes.find("f 1/1/1 2/1/1 5/2/1"));
  EXPECT_GE(o.loaded, 1u);  // the whole file
}

TEST(MeshCorruption, RandomBytesGiveALoadErrorOrAMesh) {
  std::mt19937 rng(20240611);  // fixed seed: the same files on every run
  const std::vector<std::pair<std::string, std::string>> files = {
      {"obj", roofObj()},
      {"ply", asciiPly()},
      {"ply", binaryPly()},
      {"serialized", serializedFile({serializedQuad(0.f), serializedQuad(1.f)})}};
  ScratchDir dir;
  size_t errors = 0, loaded = 0;
  for (const auto& [type, good] : files) {
    for (int variant = 0; variant < 150; ++variant) {
      std::string bytes = good;
      const int changes = 1 + int(rng() % 4);
      for (int c = 0; c < changes; ++c) bytes[rng() % bytes.size()] = char(rng() & 0xFF);
      Properties props = shapeProps(type, dir.write("corrupt." + type, bytes));
      if (type == "serialized") props.setInt("shapeIndex", int64_t(variant % 2));
      try {
        createShape(type, props);
        ++loaded;
      } catch (const LoadError&) {
        ++errors;
      }
    }
  }
  EXPECT_EQ(errors + loaded, 600u);
  EXPECT_GT(errors, 100u);  // most corruptions are detected
}

// Ctrl-C while one large mesh file loads: each loader looks at the interrupt flag inside its
// long loops (the OBJ text is handed to tinyobjloader 1 MiB at a time), so the load stops with
// Interrupted instead of running to the end of the file. Here the flag is set before the load
// starts, which each loader must see on its first look; with the flag clear the same file loads.
TEST(MeshInterrupt, EveryLoaderStopsWhenInterrupted) {
  ScratchDir dir;
  const std::pair<std::string, std::string> files[] = {{"obj", roofObj()},
                                                       {"ply", asciiPly()},
                                                       {"ply", binaryPly()},
                                                       {"serialized", serializedFile({serializedQuad(0.f)})}};
  for (const auto& [type, bytes] : files) {
    dir.write("mesh." + type, bytes);
    const Properties props = shapeProps(type, dir.file("mesh." + type));
    requestInterrupt();
    bool interrupted = false;
    try {
      createShape(type, props);
    } catch (const Interrupted&) {
      interrupted = true;
    }
    clearInterrupt();
    EXPECT_TRUE(interrupted) << type << ": loaded although an interrupt was pending";
    EXPECT_GT(meshOf(createShape(type, props)).triangleCount(), 0u) << type;
  }
}
