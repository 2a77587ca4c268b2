// Every OBJ model of the shared scenes loads into a non-empty mesh with a finite, positive area.
#include "common/paths.h"
#include "mesh_test_util.h"
#include <algorithm>
#include <cmath>
#include <iostream>

using namespace lp;
using namespace meshtest;
namespace fs = std::filesystem;

TEST(SharedModels, EveryObjLoads) {
  LP_REQUIRE_SHARED();
  std::vector<fs::path> files;
  for (const auto& scene : fs::directory_iterator(lptest::sharedDir() + "/scenes")) {
    const fs::path models = scene.path() / "models";
    if (!fs::is_directory(models)) continue;
    for (const auto& entry : fs::directory_iterator(models))
      if (entry.path().extension() == ".obj") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 200u);  // 260 models in four scenes when this test was written
  size_t triangles = 0;
  for (const fs::path& file : files) {
    std::shared_ptr<Shape> shape;
    try {
      shape = createShape("obj", shapeProps("obj", file.string()));
    } catch (const LoadError& e) {
      ADD_FAILURE() << e.describe();
      continue;
    }
    const TriangleMesh m = meshOf(shape);
    EXPECT_GT(m.triangleCount(), 0u) << file;
    EXPECT_TRUE(std::isfinite(shape->area()) && shape->area() > 0.f) << file << ": area " << shape->area();
    EXPECT_TRUE(m.normals.empty() || m.normals.size() == m.positions.size()) << file;
    triangles += m.triangleCount();
  }
  EXPECT_GT(triangles, 100000u);
  std::cout << files.size() << " models, " << triangles << " triangles\n";
}
