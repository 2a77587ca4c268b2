// The lightpath executable's output options: -r writes the image while the render is still
// running; --time-limit renders whole passes (the image equals a --spp render of as many
// passes); -q prints nothing for a clean scene; -z prints no progress; the EXR header records
// the spp and seed that were asked for, and its sampler entry names the same sample count.
#include "common/paths.h"
#include "core/image/exr_io.h"
#include "test_scenes.h"
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string lookup(const lp::ImageMetadata& md, const std::string& key) {
  for (const auto& [k, v] : md)
    if (k == key) return v;
  return "<absent>";
}

class LightpathOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lightpath-render-cli-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    scene_ = (dir_ / "room.xml").string();
    lptest::writeFile(scene_, lptest::litRoomXml());
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs lightpath with stdout and stderr in separate files; returns the exit code.
  int run(const std::string& args) {
    const std::string cmd = lptest::lightpathExe() + " -p 2 " + args + " >" + (dir_ / "out.txt").string() + " 2>" +
                            (dir_ / "err.txt").string();
    const int status = std::system(cmd.c_str());
    out_ = readText(dir_ / "out.txt");
    err_ = readText(dir_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path dir_;
  std::string scene_, out_, err_;
};

TEST_F(LightpathOutput, QuietPrintsNothingForACleanScene) {
  const std::string exr = (dir_ / "q.exr").string();
  ASSERT_EQ(run("-q -o " + exr + " " + scene_), 0) << err_;
  EXPECT_EQ(err_, "");
  EXPECT_EQ(out_, "");
  EXPECT_TRUE(fs::exists(exr));
  // Without -q the same run does talk (so the emptiness above means something).
  ASSERT_EQ(run("-o " + exr + " " + scene_), 0) << err_;
  EXPECT_NE(err_.find("Statistics"), std::string::npos) << err_;
}

TEST_F(LightpathOutput, NoProgressHasNoProgressLines) {
  const std::string exr = (dir_ / "z.exr").string();
  ASSERT_EQ(run("-z --spp 16 -o " + exr + " " + scene_), 0) << err_;
  // The progress display writes "Rendering: NN%" lines (no terminal) or a "Rendering [###]" bar.
  EXPECT_EQ(err_.find("Rendering:"), std::string::npos) << err_;
  EXPECT_EQ(err_.find("Rendering ["), std::string::npos) << err_;
  EXPECT_NE(err_.find("Statistics"), std::string::npos) << err_;  // -z is not -q
  // Without -z the progress lines are there.
  ASSERT_EQ(run("--spp 16 -o " + exr + " " + scene_), 0) << err_;
  EXPECT_NE(err_.find("Rendering:"), std::string::npos) << err_;
}

TEST_F(LightpathOutput, HeaderRecordsTheSppAndSeedAsked) {
  const std::string exr = (dir_ / "m.exr").string();
  ASSERT_EQ(run("-q --spp 3 --seed 42 -o " + exr + " " + scene_), 0) << err_;
  const lp::ImageMetadata md = lp::readEXRMetadata(exr);
  EXPECT_EQ(lookup(md, "lightpath.spp"), "3");
  // The scene's sampler asks for 4; --spp replaced that, so the header says 3 everywhere.
  EXPECT_EQ(lookup(md, "lightpath.sampler"), "independent[sampleCount=3, seed=42]");
  EXPECT_EQ(lookup(md, "lightpath.seed"), "42");
  EXPECT_EQ(lookup(md, "lightpath.invalidSamples"), "0");
  ASSERT_EQ(run("-q --spp 5 --seed 0 -o " + exr + " " + scene_), 0) << err_;
  const lp::ImageMetadata md2 = lp::readEXRMetadata(exr);
  EXPECT_EQ(lookup(md2, "lightpath.spp"), "5");
  EXPECT_EQ(lookup(md2, "lightpath.seed"), "0");
}

TEST_F(LightpathOutput, TimeLimitImageEqualsARenderOfTheSamePassCount) {
  const std::string timed = (dir_ / "timed.exr").string(), fixed = (dir_ / "fixed.exr").string();
  ASSERT_EQ(run("-q --time-limit 0.3 --seed 9 -o " + timed + " " + scene_), 0) << err_;
  const std::string spp = lookup(lp::readEXRMetadata(timed), "lightpath.spp");
  std::printf("  --time-limit 0.3 rendered %s passes\n", spp.c_str());
  ASSERT_GE(std::stoll(spp), 1);
  EXPECT_EQ(lookup(lp::readEXRMetadata(timed), "lightpath.sampler"), "independent[sampleCount=" + spp + ", seed=9]");
  ASSERT_EQ(run("-q --spp " + spp + " --seed 9 -o " + fixed + " " + scene_), 0) << err_;
  const lp::Image a = lp::readImage(timed), b = lp::readImage(fixed);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
  EXPECT_EQ(differing, 0u);
}

TEST_F(LightpathOutput, OverflowingRadianceIsReportedAndTheFileHasOnlyFinitePixels) {
  const std::string exr = (dir_ / "inf.exr").string();
  // 1e30 x 1e30 overflows float: the light's radiance is +Inf when it is evaluated.
  ASSERT_EQ(run("-z --spp 2 -D radiance=1e30 -D radianceScale=1e30 -D width=16 -D height=16 -o " + exr + " " + scene_), 0)
      << err_;
  const std::string invalid = lookup(lp::readEXRMetadata(exr), "lightpath.invalidSamples");
  std::printf("  lightpath.invalidSamples = %s\n", invalid.c_str());
  ASSERT_NE(invalid, "<absent>");
  EXPECT_GT(std::stoll(invalid), 0);
  EXPECT_NE(err_.find("invalid samples     " + invalid + " "), std::string::npos) << err_;
  const lp::Image img = lp::readImage(exr);
  ASSERT_EQ(img.width, 16);
  for (float v : img.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.f) << v;
}

TEST_F(LightpathOutput, WriteIntervalWritesAReadableImageDuringTheRender) {
  const fs::path exr = dir_ / "r.exr";
  const std::string exe = lptest::lightpathExe();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);
    execl(exe.c_str(), exe.c_str(), "-q", "-p", "1", "-r", "0.2", "--time-limit", "1.5", "-o", exr.c_str(), scene_.c_str(),
          (char*)nullptr);
    _exit(127);
  }
  // Poll while the child runs. An intermediate file has no lightpath.invalidSamples (only the
  // final write knows the render's counters).
  bool seenWhileRunning = false;
  std::string intermediateSpp, intermediateSampler;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (!seenWhileRunning && fs::exists(exr)) {
      try {
        const lp::ImageMetadata md = lp::readEXRMetadata(exr.string());
        const lp::Image img = lp::readImage(exr.string());
        if (lookup(md, "lightpath.invalidSamples") == "<absent>" && img.width == 32 && img.height == 32) {
          seenWhileRunning = true;
          intermediateSpp = lookup(md, "lightpath.spp");
          intermediateSampler = lookup(md, "lightpath.sampler");
        }
      } catch (const std::exception&) {
        // Caught between the rename and the read: try again.
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(seenWhileRunning) << "no intermediate image appeared while lightpath was running";
  const lp::ImageMetadata final = lp::readEXRMetadata(exr.string());
  std::printf("  intermediate image at %s spp, final %s spp\n", intermediateSpp.c_str(),
              lookup(final, "lightpath.spp").c_str());
  EXPECT_EQ(lookup(final, "lightpath.invalidSamples"), "0");
  EXPECT_LT(std::stoll(intermediateSpp), std::stoll(lookup(final, "lightpath.spp")));
  EXPECT_EQ(intermediateSampler, "independent[sampleCount=" + intermediateSpp + ", seed=0]");
}

}  // namespace

namespace {

// --checkpoints keeps, beside the output, the image as it was after the first pass to end past
// each time: each one is exactly a --spp render of its own pass count, and passes never fewer
// than the earlier checkpoint's. Bad lists are usage errors.
TEST_F(LightpathOutput, CheckpointsKeepTheImageOfThePassThatEndedPastEachTime) {
  const std::string timed = (dir_ / "ck.exr").string(), fixed = (dir_ / "fixed.exr").string();
  ASSERT_EQ(run("-q --time-limit 0.6 --checkpoints 0.1,0.3 --seed 9 -o " + timed + " " + scene_), 0) << err_;
  long long previous = 1;
  for (const char* name : {"ck-t0.1.exr", "ck-t0.3.exr"}) {
    const std::string file = (dir_ / name).string();
    ASSERT_TRUE(fs::exists(file)) << name;
    const lp::ImageMetadata md = lp::readEXRMetadata(file);
    const long long spp = std::stoll(lookup(md, "lightpath.spp"));
    EXPECT_GE(spp, previous) << name;
    EXPECT_LE(spp, std::stoll(lookup(lp::readEXRMetadata(timed), "lightpath.spp"))) << name;
    previous = spp;
    ASSERT_EQ(run("-q --spp " + std::to_string(spp) + " --seed 9 -o " + fixed + " " + scene_), 0) << err_;
    const lp::Image a = lp::readImage(file), b = lp::readImage(fixed);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    size_t differing = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
    EXPECT_EQ(differing, 0u) << name;
  }
  for (const char* bad : {"0.3,0.1", "0.1,x", "-1", "", "0.1,"}) {
    EXPECT_EQ(run(std::string("-q --spp 1 --checkpoints '") + bad + "' -o " + timed + " " + scene_), 2) << bad;
    EXPECT_NE(err_.find("--checkpoints"), std::string::npos) << err_;
  }
}

// --inner sets the integrator's `inner` parameter, as the header records.
TEST_F(LightpathOutput, InnerSetsTheIntegratorsInnerParameter) {
  const std::string exr = (dir_ / "inner.exr").string();
  ASSERT_EQ(run("-q -i bdpt --inner --spp 1 -o " + exr + " " + scene_), 0) << err_;
  EXPECT_EQ(lookup(lp::readEXRMetadata(exr), "lightpath.integrator.inner"), "true");
  ASSERT_EQ(run("-q -i bdpt --spp 1 -o " + exr + " " + scene_), 0) << err_;
  EXPECT_EQ(lookup(lp::readEXRMetadata(exr), "lightpath.integrator.inner"), "false");
}

}  // namespace

namespace {

// -P name=value sets a parameter of the scene's integrator with the type its text reads as, as
// the header records; a value the plugin rejects is the plugin's error at the integrator's line,
// and a -P without "=" is a usage error.
TEST_F(LightpathOutput, ParamSetsAnIntegratorParameter) {
  const std::string exr = (dir_ / "param.exr").string();
  ASSERT_EQ(run("-q -i bdpt -P maxDepth=3 -P lightImage=false -P misHeuristic=power --spp 1 -o " + exr + " " + scene_), 0)
      << err_;
  const lp::ImageMetadata md = lp::readEXRMetadata(exr);
  EXPECT_EQ(lookup(md, "lightpath.integrator.maxDepth"), "3");
  EXPECT_EQ(lookup(md, "lightpath.integrator.lightImage"), "false");
  EXPECT_EQ(lookup(md, "lightpath.integrator.misHeuristic"), "power");
  EXPECT_EQ(run("-q -i bdpt -P maxDepth=-7 --spp 1 -o " + exr + " " + scene_), 1);
  EXPECT_NE(err_.find("maxDepth"), std::string::npos) << err_;
  EXPECT_NE(err_.find("room.xml:"), std::string::npos) << err_;
  EXPECT_EQ(run("-q -i bdpt -P maxDepth --spp 1 -o " + exr + " " + scene_), 2);
  EXPECT_NE(err_.find("-P expects name=value"), std::string::npos) << err_;
}

}  // namespace
