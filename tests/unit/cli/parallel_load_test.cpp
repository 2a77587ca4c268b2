// The scene's objects are built in parallel (Builder::prebuild in core/scene/builder.cpp): the
// output must be that of a build one object after another, whatever the thread count: the
// warnings in file order, the first error in file order, the same refusals.
//
// Broken variants rejected: warnings printed as each object finishes (the -p 2 order differs
// from file order); the parallel build's error thrown out of it instead of leaving the report
// to the sequential build (another message). The shared-emitter test holds the refusal in
// place; the guard in prebuild against two threads attaching one emitter at once is there for
// a race that a test cannot provoke reliably (without it the refusal still comes, mostly).
#include "common/cli_run.h"
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class ParallelLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lightpath-parallel-load-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A grid of n x n quads, so that a mesh takes a moment to parse and meshes overlap in time.
  std::string writeMesh(const std::string& name, int n, bool broken = false) {
    std::ofstream f(dir_ / name);
    for (int y = 0; y <= n; ++y)
      for (int x = 0; x <= n; ++x) f << "v " << x << " " << y << " " << (broken && x == n / 2 && y == n / 2 ? "1e99" : "0") << "\n";
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int a = y * (n + 1) + x + 1;
        f << "f " << a << " " << a + 1 << " " << a + n + 2 << " " << a + n + 1 << "\n";
      }
    return name;
  }

  // The scene: a camera, a light and the `shapes` text (which starts on line 8).
  std::string writeScene(const std::string& shapes) {
    const std::string path = (dir_ / "scene.xml").string();
    std::ofstream f(path);
    f << "<scene version=\"0.6.0\">\n"
      << "  <integrator type=\"path\"/>\n"
      << "  <sensor type=\"perspective\"><float name=\"fov\" value=\"40\"/>\n"
      << "    <sampler type=\"independent\"><integer name=\"sampleCount\" value=\"1\"/></sampler>\n"
      << "    <film type=\"hdrfilm\"><integer name=\"width\" value=\"8\"/><integer name=\"height\" value=\"8\"/></film>\n"
      << "  </sensor>\n"
      << "  <shape type=\"sphere\"><emitter type=\"area\"/></shape>\n"
      << shapes << "</scene>\n";
    return path;
  }

  lptest::CliRun render(const std::string& scene, int threads) {
    return lptest::runLightpath("-z -p " + std::to_string(threads) + " -o '" + (dir_ / "out.exr").string() + "' '" +
                                scene + "'");
  }

  static std::vector<std::string> warningLines(const std::string& output) {
    std::vector<std::string> lines;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);)
      if (line.find("warning:") != std::string::npos) lines.push_back(line);
    return lines;
  }

  fs::path dir_;
};

TEST_F(ParallelLoad, WarningsComeInFileOrderAtAnyThreadCount) {
  // Each shape has a parameter it does not read; every other one uses its own BSDF with one too.
  std::string shapes;
  for (int i = 0; i < 8; ++i) {
    shapes += "  <shape type=\"obj\"><string name=\"filename\" value=\"" + writeMesh("m" + std::to_string(i) + ".obj", 60) +
              "\"/><float name=\"unusedShape" + std::to_string(i) + "\" value=\"1\"/>";
    if (i % 2 == 0) shapes += "<bsdf type=\"diffuse\"><float name=\"unusedBsdf" + std::to_string(i) + "\" value=\"1\"/></bsdf>";
    shapes += "</shape>\n";
  }
  const std::string scene = writeScene(shapes);
  const lptest::CliRun one = render(scene, 1);
  ASSERT_EQ(one.exitCode, 0) << one.output;
  const std::vector<std::string> expected = warningLines(one.output);
  ASSERT_EQ(expected.size(), 12u) << one.output;
  // File order: line 8 + i for shape i, its BSDF's warning before its own (children first).
  for (int i = 0, k = 0; i < 8; ++i) {
    const std::string line = "scene.xml:" + std::to_string(8 + i) + ":";
    if (i % 2 == 0) {
      EXPECT_NE(expected[k].find(line), std::string::npos) << expected[k];
      EXPECT_NE(expected[k++].find("unusedBsdf" + std::to_string(i)), std::string::npos);
    }
    EXPECT_NE(expected[k].find(line), std::string::npos) << expected[k];
    EXPECT_NE(expected[k++].find("unusedShape" + std::to_string(i)), std::string::npos);
  }
  for (int run = 0; run < 8; ++run) {
    const lptest::CliRun two = render(scene, 2);
    ASSERT_EQ(two.exitCode, 0) << two.output;
    EXPECT_EQ(warningLines(two.output), expected) << two.output;
    EXPECT_NE(two.output.find("in parallel"), std::string::npos) << two.output;  // the parallel build ran
  }
}

TEST_F(ParallelLoad, TheFirstBrokenMeshInFileOrderIsTheOneReported) {
  // The first broken mesh is the largest, so a thread finishes the second one first.
  const std::string scene = writeScene(
      "  <shape type=\"obj\"><string name=\"filename\" value=\"" + writeMesh("good.obj", 40) + "\"/></shape>\n" +
      "  <shape type=\"obj\"><string name=\"filename\" value=\"" + writeMesh("first.obj", 150, true) + "\"/></shape>\n" +
      "  <shape type=\"obj\"><string name=\"filename\" value=\"" + writeMesh("second.obj", 4, true) + "\"/></shape>\n");
  const lptest::CliRun one = render(scene, 1);
  ASSERT_EQ(one.exitCode, 1) << one.output;
  ASSERT_NE(one.output.find("first.obj"), std::string::npos) << one.output;
  EXPECT_EQ(one.output.find("second.obj"), std::string::npos) << one.output;
  for (int run = 0; run < 6; ++run) {
    const lptest::CliRun two = render(scene, 2);
    EXPECT_EQ(two.exitCode, 1);
    EXPECT_EQ(two.output, one.output);
  }
}

TEST_F(ParallelLoad, AnEmitterSharedByTwoShapesIsStillRefused) {
  const std::string scene = writeScene(
      "  <emitter type=\"area\" id=\"glow\"/>\n"
      "  <shape type=\"rectangle\"><ref id=\"glow\"/></shape>\n"
      "  <shape type=\"rectangle\"><ref id=\"glow\"/></shape>\n");
  for (int threads : {1, 2, 2, 2}) {
    const lptest::CliRun r = render(scene, threads);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("an area emitter can belong to one shape only"), std::string::npos) << r.output;
  }
}

}  // namespace
