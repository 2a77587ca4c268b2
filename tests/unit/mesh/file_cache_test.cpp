// While a scene builds, shapes that name one OBJ file share one parse of it (core/file_cache.h);
// each shape still applies its own settings, a failed parse is not shared, and the next build
// reads the file again.
//
// Broken variants rejected: flipTexCoords left out of the key (the third shape gets the first
// one's uvs); the cache not emptied after the build (the rewritten file is not read).
#include "core/file_cache.h"
#include "core/math/transform.h"
#include "mesh_test_util.h"

using namespace lp;
using meshtest::createShape;
using meshtest::meshOf;
using meshtest::shapeProps;

namespace {

// Two triangles with normals and uvs.
const char* kQuad =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vn 0 0 1\nvt 0 0.25\nvt 1 0.25\nvt 1 1\nvt 0 1\n"
    "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(ObjFileCache, ShapesNamingOneFileKeepTheirOwnSettings) {
  meshtest::ScratchDir dir;
  const std::string file = dir.file("quad.obj");
  writeFile(file, kQuad);
  const FileCacheScope building;
  const TriangleMesh plain = meshOf(createShape("obj", shapeProps("obj", file)));
  Properties faceted = shapeProps("obj", file);
  faceted.setBool("faceNormals", true);
  faceted.setTransform("toWorld", Transform::scale(Vec3(2.f)));
  const auto facetedShape = createShape("obj", faceted);
  Properties unflipped = shapeProps("obj", file);
  unflipped.setBool("flipTexCoords", false);
  const TriangleMesh keep = meshOf(createShape("obj", unflipped));

  ASSERT_EQ(plain.triangleCount(), 2u);
  EXPECT_FALSE(plain.normals.empty());
  EXPECT_TRUE(facetedShape->mesh()->normals.empty());
  EXPECT_FLOAT_EQ(facetedShape->area(), 4.f);
  EXPECT_FLOAT_EQ(facetedShape->mesh()->positions[1].x, 2.f);
  ASSERT_EQ(keep.uvs.size(), plain.uvs.size());
  EXPECT_FLOAT_EQ(plain.uvs[0].y, 0.75f);  // 1 - 0.25: flipped by default
  EXPECT_FLOAT_EQ(keep.uvs[0].y, 0.25f);
}

TEST(ObjFileCache, OneParsePerBuildAndTheNextBuildReadsTheFileAgain) {
  meshtest::ScratchDir dir;
  const std::string file = dir.file("grow.obj");
  writeFile(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  {
    const FileCacheScope building;
    EXPECT_EQ(meshOf(createShape("obj", shapeProps("obj", file))).triangleCount(), 1u);
    writeFile(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
    // The same build: the first parse is used again (the file is read once per build).
    EXPECT_EQ(meshOf(createShape("obj", shapeProps("obj", file))).triangleCount(), 1u);
  }
  const FileCacheScope nextBuild;
  EXPECT_EQ(meshOf(createShape("obj", shapeProps("obj", file))).triangleCount(), 2u);
}

TEST(ObjFileCache, ABrokenFileFailsForEveryShapeThatNamesIt) {
  meshtest::ScratchDir dir;
  const std::string file = dir.file("broken.obj");
  writeFile(file, "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  const FileCacheScope building;
  for (int shape = 0; shape < 2; ++shape) {
    Properties props("obj");
    props.setString("filename", file, SourceLocation{"scene.xml", 10 + shape, 5});
    try {
      createShape("obj", props);
      ADD_FAILURE() << "shape " << shape << " loaded a broken file";
    } catch (const LoadError& e) {
      EXPECT_NE(e.describe().find("scene.xml:" + std::to_string(10 + shape) + ":5"), std::string::npos) << e.describe();
      EXPECT_NE(e.describe().find("is not a finite number"), std::string::npos) << e.describe();
    }
  }
}
