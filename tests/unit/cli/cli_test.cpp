// The command line against bad input: every case gives one clear message with file:line:col
// and exit code 1, usage errors exit with 2 (as README.md promises), never a crash (no signal);
// outputs are written atomically; Ctrl-C still writes the partial image. Locations are checked
// to the column: the expected column is where the offending text stands in the file written.
//
// Broken variants rejected: main() returning 2 for a LoadError (these tests used to accept any
// non-zero code; now 12 tests fail with "Which is: 2"; the two unknown-plugin tests leave
// through the missing-plugin report, which has its own exit); and stray text reported at the
// element holding it, as the reader did before: "text.xml:1:1: error: <scene> contains text",
// where the text stands at 7:26.
#include "common/cli_run.h"
#include "common/paths.h"
#include "core/image/image.h"
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using lptest::CliRun;
CliRun lightpath(const std::string& args) { return lptest::runLightpath(args); }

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
  // Bad input: exit code 1, and the message "<location>: error: ..." containing `phrase`.
  void expectBadInputAt(const CliRun& r, const std::string& location, const std::string& phrase) {
    ASSERT_FALSE(location.empty());
    EXPECT_NE(r.output.find(location + ": error: "), std::string::npos)
        << "expected \"" << location << ": error: \" in: " << r.output;
    expectBadInput(r, phrase);
  }
  // Bad input without a place in a file (the scene file itself is missing).
  void expectBadInput(const CliRun& r, const std::string& phrase) {
    ASSERT_FALSE(phrase.empty()) << "every error must be checked for what it says";
    EXPECT_FALSE(r.crashed) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(phrase), std::string::npos) << "expected \"" << phrase << "\" in: " << r.output;
  }
  void expectUsageError(const CliRun& r, const std::string& phrase) {
    ASSERT_FALSE(phrase.empty());
    EXPECT_FALSE(r.crashed) << r.output;
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(phrase), std::string::npos) << "expected \"" << phrase << "\" in: " << r.output;
  }
  // "path:line:col" of the first `needle` on line `line` of the file, moved `shift` characters
  // on: the place an error about that text must name.
  static std::string locate(const std::string& path, int line, const std::string& needle, int shift = 0) {
    std::ifstream f(path);
    std::string text;
    for (int i = 0; i < line && std::getline(f, text); ++i) {
    }
    const size_t column = text.find(needle);
    EXPECT_NE(column, std::string::npos) << "\"" << needle << "\" is not on line " << line << " of " << path;
    return path + ":" + std::to_string(line) + ":" + std::to_string(int(column) + 1 + shift);
  }
  fs::path dir_;
};

TEST_F(CommandLine, MalformedXml) {
  // The parser reports where it cannot go on: at an unquoted value, its first character; at an
  // unfinished start tag, the '<' of the next tag; at a wrong end tag, that tag's name.
  const std::string unquoted = writeScene("unquoted.xml", "  <shape type=sphere/>");
  expectBadInputAt(lightpath("-q " + unquoted), locate(unquoted, 7, "sphere"), "malformed XML: Error parsing element attribute");
  const std::string unfinished = writeScene("bad.xml", "  <shape type=\"sphere\">\n  <oops");
  expectBadInputAt(lightpath("-q " + unfinished), locate(unfinished, 9, "</scene>"), "malformed XML: Error parsing start element tag");
  const std::string mismatched = writeScene("end.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"1\"></shape>");
  expectBadInputAt(lightpath("-q " + mismatched), locate(mismatched, 7, "</shape>", 2), "malformed XML: Start-end tags mismatch");
}

TEST_F(CommandLine, CheckReportsTheProblemOfEveryObject) {
  // Three objects with an error each, and a fourth that uses a failed one: --check names the
  // three at their places and counts them; a render stops at the first.
  const std::string s = writeScene("three.xml",
                                   "  <bsdf type=\"diffuse\" id=\"red\"><rgb name=\"reflectance\" value=\"-1, 0, 0\"/></bsdf>\n"
                                   "  <shape type=\"obj\"><string name=\"filename\" value=\"nothere.obj\"/></shape>\n"
                                   "  <shape type=\"rectangle\"><ref id=\"red\"/></shape>\n"
                                   "  <emitter type=\"point\"><spectrum name=\"intensity\" value=\"-100\"/></emitter>");
  const CliRun check = lightpath("--check -q " + s);
  expectBadInputAt(check, locate(s, 7, "<rgb"), "\"reflectance\": must be finite and not negative");
  expectBadInputAt(check, locate(s, 8, "<string"), "file not found");
  expectBadInputAt(check, locate(s, 10, "<spectrum"), "\"intensity\" must be finite and not negative");
  EXPECT_NE(check.output.find("3 problem(s) in " + s), std::string::npos) << check.output;
  const CliRun render = lightpath("-q " + s);
  expectBadInputAt(render, locate(s, 7, "<rgb"), "must be finite and not negative");
  EXPECT_EQ(render.output.find("file not found"), std::string::npos) << render.output;
}

TEST_F(CommandLine, StrayTextIsReportedWhereItStands) {
  const std::string s = writeScene("text.xml", "  <shape type=\"sphere\"/> &amp; more");
  expectBadInputAt(lightpath("-q " + s), locate(s, 7, "&amp;"), "<scene> contains text \"& more\"");
}

TEST_F(CommandLine, UnknownTag) {
  const std::string s = writeScene("tag.xml", "  <shapes type=\"sphere\"/>");
  expectBadInputAt(lightpath("-q " + s), locate(s, 7, "<shapes"), "unknown tag <shapes> in <scene>");
}

TEST_F(CommandLine, UnknownPluginListsTheAvailableOnes) {
  const std::string s = writeScene("plugin.xml", "  <shape type=\"sphere\"><bsdf type=\"velvet\"/></shape>");
  const CliRun r = lightpath("-q " + s);
  expectBadInputAt(r, locate(s, 7, "<bsdf"), "unknown bsdf plugin \"velvet\"");
  EXPECT_NE(r.output.find("diffuse"), std::string::npos) << r.output;
}

TEST_F(CommandLine, UnknownIntegratorNamedOnTheCommandLine) {
  const std::string s = writeScene("i.xml", "  <shape type=\"sphere\"/>");
  const CliRun r = lightpath("-q -i nosuch " + s);
  expectBadInputAt(r, locate(s, 2, "<integrator"), "unknown integrator plugin \"nosuch\"");
  EXPECT_NE(r.output.find("path"), std::string::npos);
}

TEST_F(CommandLine, WrongValueType) {
  const std::string s = writeScene("value.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"big\"/></shape>");
  expectBadInputAt(lightpath("-q " + s), locate(s, 7, "value=\"big\""), "attribute value=\"big\" of <float name=\"radius\"> is not a finite number");
}

TEST_F(CommandLine, ParameterOfTheWrongKind) {
  const std::string s = writeScene("kind.xml", "  <shape type=\"sphere\"><string name=\"radius\" value=\"2\"/></shape>");
  expectBadInputAt(lightpath("-q " + s), locate(s, 7, "<string"), "parameter \"radius\" of \"sphere\" must be a float, not a string");
}

TEST_F(CommandLine, MissingMeshFile) {
  const std::string s = writeScene("mesh.xml", "  <shape type=\"obj\"><string name=\"filename\" value=\"nothere.obj\"/></shape>");
  expectBadInputAt(lightpath("-q " + s), locate(s, 7, "<string"), "file not found: " + (dir_ / "nothere.obj").string());
}

TEST_F(CommandLine, MissingTextureFile) {
  const std::string s = writeScene(
      "tex.xml", "  <shape type=\"sphere\"><bsdf type=\"diffuse\">\n    <texture type=\"bitmap\" name=\"reflectance\"><string "
                 "name=\"filename\" value=\"nothere.png\"/></texture></bsdf></shape>");
  expectBadInputAt(lightpath("-q " + s), locate(s, 8, "<string"), "file not found: " + (dir_ / "nothere.png").string());
}

TEST_F(CommandLine, MissingAndUnreadableSceneFiles) {
  const std::string absent = (dir_ / "absent.xml").string();
  expectBadInput(lightpath("-q " + absent), "scene file \"" + absent + "\" does not exist");
  // A folder where a file is expected (root can read any file, so permissions prove nothing).
  const std::string folder = (dir_ / "folder.xml").string();
  fs::create_directories(folder);
  expectBadInput(lightpath("-q " + folder), "scene file \"" + folder + "\" is a directory");
}

TEST_F(CommandLine, OutOfRangeParameters) {
  const std::string depth = writeScene("depth.xml", "  <shape type=\"sphere\"/>", "<integer name=\"maxDepth\" value=\"0\"/>");
  expectBadInputAt(lightpath("-q " + depth), locate(depth, 2, "<integer"), "\"maxDepth\": must be -1 (unbounded) or at least 1");
  const std::string radius = writeScene("radius.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"-1\"/></shape>");
  expectBadInputAt(lightpath("-q " + radius), locate(radius, 7, "<float"), "\"radius\": must be positive");
}

TEST_F(CommandLine, UnreadParameterWarnsAndFailsUnderW) {
  const std::string s = writeScene("unread.xml", "  <shape type=\"sphere\"><float name=\"radiuss\" value=\"1\"/></shape>");
  const std::string out = (dir_ / "out.exr").string();
  const CliRun warn = lightpath("-q -o " + out + " " + s);
  EXPECT_EQ(warn.exitCode, 0) << warn.output;
  EXPECT_NE(warn.output.find(locate(s, 7, "<float")), std::string::npos) << warn.output;
  EXPECT_NE(warn.output.find("radiuss"), std::string::npos) << warn.output;
  expectBadInputAt(lightpath("-q -w -o " + out + " " + s), locate(s, 7, "<float"),
                   "parameter \"radiuss\" is not used by \"sphere\" (warnings are errors: -w)");
}

TEST_F(CommandLine, BadOptionsAreUsageErrors) {
  expectUsageError(lightpath("--spp 0 x.xml"), "lightpath: --spp needs a positive number");
  expectUsageError(lightpath("-p -3 x.xml"), "lightpath: -p needs a positive number of threads");
  expectUsageError(lightpath("--bogus x.xml"), "lightpath: unrecognised option '--bogus'");
  expectUsageError(lightpath("-D novalue x.xml"), "lightpath: -D expects name=value, got \"novalue\"");
  expectUsageError(lightpath(""), "lightpath: no scene file given");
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
  expectBadInputAt(lightpath("-q -w -i path --strategies --spp 1 -o " + out + " " + s), locate(s, 2, "<integrator"),
                   "parameter \"strategies\" is not used by \"path\"");

  const std::string bare = (dir_ / "bare.xml").string();
  std::ofstream(bare) << "<scene version=\"0.6.0\">\n  <sensor type=\"perspective\"/>\n</scene>\n";
  expectBadInputAt(lightpath("-q --strategies -o " + out + " " + bare), locate(bare, 1, "<scene"),
                   "--strategies needs an integrator: the scene names none");
}

// A -D that no file of the scene refers to is almost always a typo: a warning at the scene, an
// error under -w; a -D the scene uses is silent.
TEST_F(CommandLine, WarnsOfAnUnlitOrClippedAwayScene) {
  auto sceneWith = [&](const std::string& name, const std::string& sensorExtra, const std::string& shapes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << "<scene version=\"0.6.0\"><sensor type=\"perspective\">" << sensorExtra
                        << "<transform name=\"toWorld\"><lookat origin=\"0, 0, 5\" target=\"0, 0, 0\"/></transform>"
                        << "</sensor>" << shapes << "</scene>\n";
    return path;
  };
  const std::string lit = "<shape type=\"sphere\"><emitter type=\"area\"/></shape>";
  const CliRun dark = lightpath("--check " + sceneWith("dark.xml", "", "<shape type=\"sphere\"/>"));
  EXPECT_EQ(dark.exitCode, 0) << dark.output;
  EXPECT_NE(dark.output.find("warning: the scene has no emitter"), std::string::npos) << dark.output;
  const CliRun near = lightpath("--check " + sceneWith("near.xml", "<float name=\"nearClip\" value=\"100\"/><float name=\"farClip\" value=\"1000\"/>", lit));
  EXPECT_EQ(near.exitCode, 0) << near.output;
  EXPECT_NE(near.output.find("every shape is nearer to the camera than its nearClip (100"), std::string::npos) << near.output;
  const CliRun far = lightpath("--check " + sceneWith("far.xml", "<float name=\"farClip\" value=\"2\"/>", lit));
  EXPECT_NE(far.output.find("every shape is farther from the camera than its farClip (2"), std::string::npos) << far.output;
  const CliRun fine = lightpath("--check " + sceneWith("fine.xml", "", lit));
  EXPECT_EQ(fine.exitCode, 0) << fine.output;
  EXPECT_EQ(fine.output.find("warning"), std::string::npos) << fine.output;
}

TEST_F(CommandLine, ACameraMayBeMirroredOrScaledButNotSheared) {
  // Mitsuba's scenes flip the image with <scale x="-1"/>; a uniform scale leaves directions
  // alone. A shear or an uneven scale would make light tracing's importance disagree with the
  // camera rays, so it is an error at the transform.
  auto camera = [&](const std::string& name, const std::string& transform) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << "<scene version=\"0.6.0\"><sensor type=\"perspective\">\n"
                        << "<transform name=\"toWorld\">" << transform << "<lookat origin=\"0, 0, 5\" target=\"0, 0, 0\"/></transform>\n"
                        << "</sensor><shape type=\"sphere\"><emitter type=\"area\"/></shape></scene>\n";
    return path;
  };
  for (const char* ok : {"<scale x=\"-1\"/>", "<scale value=\"3\"/>", ""}) {
    const CliRun r = lightpath("--check -q " + camera("ok.xml", ok));
    EXPECT_EQ(r.exitCode, 0) << ok << ": " << r.output;
  }
  for (const char* bad : {"<scale x=\"2\"/>", "<matrix value=\"1 0.5 0 0  0 1 0 0  0 0 1 0  0 0 0 1\"/>"}) {
    const std::string path = camera("bad.xml", bad);
    expectBadInputAt(lightpath("--check -q " + path), locate(path, 2, "<transform"),
                     "the camera's toWorld must be a rotation, a uniform scale, a mirror and a translation");
  }
}

TEST_F(CommandLine, ADefineTheSceneNeverUsesIsAWarning) {
  const std::string s = writeLitScene("lit.xml");
  const std::string out = (dir_ / "d.exr").string();
  const CliRun unused = lightpath("-q -z --spp 1 -D sp=16 -o " + out + " " + s);
  EXPECT_EQ(unused.exitCode, 0) << unused.output;
  EXPECT_NE(unused.output.find("warning: -D sp=16 is not used: no file of the scene refers to $sp"), std::string::npos)
      << unused.output;
  expectBadInput(lightpath("-q -z -w --spp 1 -D sp=16 -o " + out + " " + s), "-D sp=16 is not used");
  const std::string withParameter = writeScene("param.xml", "  <default name=\"r\" value=\"1\"/>\n"
                                                            "  <shape type=\"sphere\"><float name=\"radius\" value=\"$r\"/>"
                                                            "<emitter type=\"area\"/></shape>");
  const CliRun used = lightpath("-q -z --spp 1 -D r=0.5 -o " + out + " " + withParameter);
  EXPECT_EQ(used.exitCode, 0) << used.output;
  EXPECT_EQ(used.output.find("is not used"), std::string::npos) << used.output;
}

TEST_F(CommandLine, FailedRenderLeavesTheExistingOutputIntact) {
  const std::string out = (dir_ / "keep.exr").string();
  const std::string good = writeScene("good.xml", "  <shape type=\"sphere\"/>");
  ASSERT_EQ(lightpath("-q --spp 1 -o " + out + " " + good).exitCode, 0);
  const auto before = fs::file_size(out);
  const std::string bad = writeScene("broken.xml", "  <shape type=\"sphere\"><float name=\"radius\" value=\"x\"/></shape>");
  expectBadInputAt(lightpath("-q -o " + out + " " + bad), locate(bad, 7, "value=\"x\""), "is not a finite number");
  EXPECT_EQ(fs::file_size(out), before);
  EXPECT_NO_THROW(lp::readImage(out));
}

// Starts `cmd` through the shell, sends it `signal` after `delay`, and returns its wait status.
int runAndSignal(const std::string& cmd, int signal, std::chrono::seconds delay) {
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd + " >/dev/null 2>&1").c_str(), (char*)nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

// An interrupt inside a long pass is answered within a tile, not at the end of the pass: a pass
// of bdpt at 2048 x 2048 takes far longer than the 2 s before the signal, and the render stops
// with no whole pass, so nothing is written (a half pass is undone, never written).
TEST_F(CommandLine, InterruptInsideALongPassStopsItAndWritesNoHalfPass) {
  LP_REQUIRE_SHARED();
  const std::string out = (dir_ / "half.exr").string();
  const std::string cmd = lptest::lightpathExe() + " -q --spp 4 -i bdpt -D width=2048 -D height=2048 -o " + out + " " +
                          lptest::sharedDir() + "/scenes/cornell-box/bench.xml";
  const int status = runAndSignal(cmd, SIGINT, std::chrono::seconds(2));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(out)) << "an image of no whole pass was written";
}

TEST_F(CommandLine, InterruptWritesThePartialImage) {
  LP_REQUIRE_SHARED();
  // Ctrl-C (SIGINT) and a scheduler's SIGTERM both stop at the pass boundary and write the
  // partial image; the exit code is 128 + the signal, as shells report it.
  for (const auto& [signal, code] : {std::pair<int, int>{SIGINT, 130}, std::pair<int, int>{SIGTERM, 143}}) {
    const std::string out = (dir_ / ("partial-" + std::to_string(signal) + ".exr")).string();
    const std::string cmd = lptest::lightpathExe() + " -q --spp 100000 -i path -o " + out + " " + lptest::sharedDir() +
                            "/scenes/cornell-box/bench.xml";
    const int status = runAndSignal(cmd, signal, std::chrono::seconds(3));
    ASSERT_TRUE(WIFEXITED(status)) << "signal " << signal;
    EXPECT_EQ(WEXITSTATUS(status), code) << "signal " << signal;
    const lp::Image img = lp::readImage(out);
    EXPECT_EQ(img.width, 256);
    double sum = 0;
    for (float v : img.pixels) sum += v;
    EXPECT_GT(sum, 0.0);
  }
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

// Every shared scene file loads completely: --check reports no problem (exit 0, and -q
// leaves nothing to print).
TEST(SharedScenes, EveryBenchAndSceneFileLoads) {
  LP_REQUIRE_SHARED();
  int files = 0;
  for (const auto& dir : fs::directory_iterator(lptest::sharedDir() + "/scenes")) {
    for (const char* name : {"bench.xml", "bench-arealight.xml", "scene.xml"}) {
      const fs::path file = dir.path() / name;
      if (!fs::exists(file)) continue;
      ++files;
      const CliRun r = lightpath("--check -q " + file.string());
      EXPECT_FALSE(r.crashed) << file;
      EXPECT_EQ(r.exitCode, 0) << file << ": " << r.output;
      EXPECT_EQ(r.output, "") << file;
    }
  }
  EXPECT_EQ(files, 13);
}

}  // namespace
