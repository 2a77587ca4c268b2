// The command line against bad input: every case gives one clear message with file:line and a
// non-zero exit, never a crash (no signal); outputs are written atomically; Ctrl-C still
// writes the partial image.
#include "common/paths.h"
#include "core/image/image.h"
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int exitCode = -1;
  bool crashed = false;
  std::string output;  // stdout and stderr
};

CliRun lightpath(const std::string& args) {
  const std::string cmd = lptest::lightpathExe() + " " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.crashed = WIFSIGNALED(status);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lightpath-cli-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A small valid scene with `extra` inserted before </scene>.
  std::string writeScene(const std::string& name, const std::string& extra, const std::string& integrator = "") {
    const std::string path = (dir_ / name).string();
    std::ofstream f(path);
    f << "<scene version=\"0.6.0\">\n"                                        // line 1
      << "  <integrator type=\"path\">" << integrator << "</integrator>\n"   // line 2
      << "  <sensor type=\"perspective\"><float name=\"fov\" value=\"40\"/>\n"  // line 3
      << "    <sampler type=\"independent\"><integer name=\"sampleCount\" value=\"2\"/></sampler>\n"
      << "    <film type=\"hdrfilm\"><integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/></film>\n"
      << "  </sensor>\n"                                                        // line 6
      << extra << "\n</scene>\n";
    return path;
  }
  // The small scene with a glowing sphere over a rectangle, for renders that must succeed.
  std::string writeLitScene(const std::string& name) {
    return writeScene(name, "  <shape type=\"sphere\"><emitter type=\"area\"/></shape>  <shape type=\"rectangle\"/>");
  }
  void expectError(const CliRun& r, const std::string& where, const std::string& phrase) {
    EXPECT_FALSE(r.crashed) << r.output;
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(where), std::string::npos) << "expected \"" << where << "\" in: " << r.output;
    EXPECT_NE(r.output.find(phrase), std::string::npos) << "expected \"" << phrase << "\" in: " << r.output;
  }
  fs::path dir_;
};

TEST_F(CommandLine, MalformedXml) {
  const std::string s = writeScene("bad.xml", "  <shape type=\"sphere\">\n  <oops");
  expectError(lightpath("-q " + s), "bad.xml:", "error");
}

TEST_F(CommandLine, UnknownTag) {
  const std::string s = writeScene("tag.xml", "  <shapes type=\"sphere\"/>");
  expectError(lightpath("-q " + s), "tag.xml:7", "shapes");
}

TEST_F(CommandLine, UnknownPluginListsTheAvailableOnes) {
  const std::string s = writeScene("plugin.xml", "  <shape type=\"sphere\"><bsdf type=\"velvet\"/></shape>");
  const CliRun r = lightpath("-q " + s);
  expectError(r, "plugin.xml:7", "unknown bsdf plugin \"velvet\"");
  EXPECT_NE(r.output.find("diffuse"), std::string::npos) << r.output;
}

TEST_F(CommandLine, UnknownIntegratorNamedOnTheCommandLine) {
  const std::string s = writeScene("i.xml", "  <shape type=\"sphere\"/>");
  const CliRun r = lightpath("-q -i nosuch " + s);
  expectError(r, "i.xml:2", "unknown integrator plugin \"nosuch\"");
  EXPECT_NE(r.output.find("path"), std::string::npos);
}

TEST_F(CommandLine, WrongValueType) {
  const std::string s = writeScene("value.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"big\"/></shape>");
  expectError(lightpath("-q " + s), "value.xml:7", "big");
}

TEST_F(CommandLine, ParameterOfTheWrongKind) {
  const std::string s = writeScene("kind.xml", "  <shape type=\"sphere\"><string name=\"radius\" value=\"2\"/></shape>");
  expectError(lightpath("-q " + s), "kind.xml:7", "radius");
}

TEST_F(CommandLine, MissingMeshFile) {
  const std::string s = writeScene("mesh.xml", "  <shape type=\"obj\"><string name=\"filename\" value=\"nothere.obj\"/></shape>");
  expectError(lightpath("-q " + s), "mesh.xml:7", "nothere.obj");
}

TEST_F(CommandLine, MissingTextureFile) {
  const std::string s = writeScene(
      "tex.xml", "  <shape type=\"sphere\"><bsdf type=\"diffuse\">\n    <texture type=\"bitmap\" name=\"reflectance\"><string "
                 "name=\"filename\" value=\"nothere.png\"/></texture></bsdf></shape>");
  expectError(lightpath("-q " + s), "tex.xml:8", "nothere.png");
}

TEST_F(CommandLine, MissingAndUnreadableSceneFiles) {
  expectError(lightpath("-q " + (dir_ / "absent.xml").string()), "absent.xml", "");
  // A folder where a file is expected (root can read any file, so permissions prove nothing).
  fs::create_directories(dir_ / "folder.xml");
  expectError(lightpath("-q " + (dir_ / "folder.xml").string()), "folder.xml", "");
}

TEST_F(CommandLine, OutOfRangeParameters) {
  expectError(lightpath("-q " + writeScene("depth.xml", "  <shape type=\"sphere\"/>",
                                           "<integer name=\"maxDepth\" value=\"0\"/>")),
              "depth.xml:2", "maxDepth");
  expectError(lightpath("-q " + writeScene("radius.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"-1\"/></shape>")),
              "radius.xml:7", "radius");
}

TEST_F(CommandLine, UnreadParameterWarnsAndFailsUnderW) {
  const std::string s = writeScene("unread.xml", "  <shape type=\"sphere\"><float name=\"radiuss\" value=\"1\"/></shape>");
  const std::string out = (dir_ / "out.exr").string();
  const CliRun warn = lightpath("-q -o " + out + " " + s);
  EXPECT_EQ(warn.exitCode, 0) << warn.output;
  EXPECT_NE(warn.output.find("unread.xml:7"), std::string::npos) << warn.output;
  EXPECT_NE(warn.output.find("radiuss"), std::string::npos) << warn.output;
  expectError(lightpath("-q -w -o " + out + " " + s), "unread.xml:7", "radiuss");
}

TEST_F(CommandLine, BadOptionsAreUsageErrors) {
  EXPECT_EQ(lightpath("--spp 0 x.xml").exitCode, 2);
  EXPECT_EQ(lightpath("-p -3 x.xml").exitCode, 2);
  EXPECT_EQ(lightpath("--bogus x.xml").exitCode, 2);
  EXPECT_EQ(lightpath("-D novalue x.xml").exitCode, 2);
  EXPECT_EQ(lightpath("").exitCode, 2);
  EXPECT_EQ(lightpath("--help").exitCode, 0);
}

TEST_F(CommandLine, WritesExrWithMetadataAndPng) {
  const std::string s = writeLitScene("ok.xml");
  const std::string out = (dir_ / "ok.exr").string();
  const CliRun r = lightpath("-q --spp 3 --seed 5 -o " + out + " " + s);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const lp::Image img = lp::readImage(out);
  EXPECT_EQ(img.width, 16);
  EXPECT_EQ(img.height, 16);
  EXPECT_TRUE(fs::exists(dir_ / "ok.png"));
  std::ifstream f(out, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("lightpath.integrator"), std::string::npos);
  EXPECT_NE(bytes.find("lightpath.seed"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos);
}

// --strategies sets the integrator's `strategies` switch: bdpt writes one weighted and one
// unweighted image per (s, t) beside the output; an integrator without it warns (an error
// under -w); a scene without an integrator is told to name one.
TEST_F(CommandLine, StrategiesSwitchWritesPerStrategyImages) {
  const std::string s = writeLitScene("st.xml");
  const std::string out = (dir_ / "st.exr").string();
  const CliRun r = lightpath("-q -i bdpt --strategies --spp 2 -o " + out + " " + s);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  int weighted = 0, unweighted = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    weighted += name.find("-weighted.exr") != std::string::npos;
    unweighted += name.find("-unweighted.exr") != std::string::npos;
  }
  EXPECT_EQ(weighted, 2 + 3 + 4 + 5 + 6) << "lengths 1..5 (strategyMaxDepth 5) have 2..6 strategies";
  EXPECT_EQ(unweighted, weighted);
  EXPECT_EQ(lp::readImage((dir_ / "st-s1-t2-weighted.exr").string()).width, 16);

  const CliRun path = lightpath("-q -i path --strategies --spp 1 -o " + out + " " + s);
  EXPECT_EQ(path.exitCode, 0) << path.output;
  EXPECT_NE(path.output.find("\"strategies\" is not used by \"path\""), std::string::npos) << path.output;
  expectError(lightpath("-q -w -i path --strategies --spp 1 -o " + out + " " + s), "st.xml:2", "strategies");

  const std::string bare = (dir_ / "bare.xml").string();
  std::ofstream(bare) << "<scene version=\"0.6.0\">\n  <sensor type=\"perspective\"/>\n</scene>\n";
  expectError(lightpath("-q --strategies -o " + out + " " + bare), "bare.xml:1", "needs an integrator");
}

TEST_F(CommandLine, FailedRenderLeavesTheExistingOutputIntact) {
  const std::string out = (dir_ / "keep.exr").string();
  const std::string good = writeScene("good.xml", "  <shape type=\"sphere\"/>");
  ASSERT_EQ(lightpath("-q --spp 1 -o " + out + " " + good).exitCode, 0);
  const auto before = fs::file_size(out);
  const std::string bad = writeScene("broken.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"x\"/></shape>");
  EXPECT_NE(lightpath("-q -o " + out + " " + bad).exitCode, 0);
  EXPECT_EQ(fs::file_size(out), before);
  EXPECT_NO_THROW(lp::readImage(out));
}

TEST_F(CommandLine, InterruptWritesThePartialImage) {
  LP_REQUIRE_SHARED();
  const std::string out = (dir_ / "partial.exr").string();
  const std::string cmd = lptest::lightpathExe() + " -q --spp 100000 -i path -o " + out + " " + lptest::sharedDir() +
                          "/scenes/cornell-box/bench.xml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >/dev/null 2>&1").c_str(), (char*)nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const lp::Image img = lp::readImage(out);
  EXPECT_EQ(img.width, 256);
  double sum = 0;
  for (float v : img.pixels) sum += v;
  EXPECT_GT(sum, 0.0);
}

}  // namespace

namespace {

// docs/plugins.md is generated; this keeps it in step with the plugins' descriptions.
TEST(PluginDocs, DocsMatchTheGeneratedReference) {
  const std::string cmd = lptest::lightpathExe() + " --plugin-docs";
  FILE* p = popen(cmd.c_str(), "r");
  std::string generated;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) generated.append(buf, n);
  ASSERT_EQ(pclose(p), 0);
  std::ifstream f(lptest::sourceDir() + "/docs/plugins.md");
  const std::string stored((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(generated.find("### `path`"), std::string::npos);
  EXPECT_EQ(stored, generated) << "docs/plugins.md is out of date: run build/lightpath --plugin-docs > docs/plugins.md";
}

}  // namespace

namespace {

// Every shared scene file loads completely (all plugins present, no error) or, while a
// plugin is still missing, reports exactly the missing plugins and nothing else — never a crash.
TEST(SharedScenes, EveryBenchAndSceneFileLoadsOrNamesWhatIsMissing) {
  LP_REQUIRE_SHARED();
  int files = 0;
  for (const auto& dir : fs::directory_iterator(lptest::sharedDir() + "/scenes")) {
    for (const char* name : {"bench.xml", "bench-arealight.xml", "scene.xml"}) {
      const fs::path file = dir.path() / name;
      if (!fs::exists(file)) continue;
      ++files;
      const CliRun r = lightpath("--check -q " + file.string());
      EXPECT_FALSE(r.crashed) << file;
      if (r.exitCode == 0) continue;
      EXPECT_EQ(r.exitCode, 1) << file << ": " << r.output;
      std::istringstream lines(r.output);
      std::string line;
      while (std::getline(lines, line))
        EXPECT_TRUE(line.find("unknown") != std::string::npos || line.find("plugin(s) missing") != std::string::npos)
            << file << ": " << line;
    }
  }
  EXPECT_EQ(files, 13);
}

}  // namespace
