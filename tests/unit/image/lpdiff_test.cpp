// lpdiff as a user runs it: exit status 0 / 1 / 2, printed numbers, the error image.
#include "core/image/image.h"
#include "test_images.h"
#include <gtest/gtest.h>
#include <cstdio>
#include <sys/wait.h>

using imagetest::ScratchDir;

namespace {

struct ToolRun {
  int status = -1;
  std::string output;
};

ToolRun lpdiff(const std::string& arguments) {
  const std::string command = std::string(LIGHTPATH_BINARY_DIR) + "/lpdiff " + arguments + " 2>&1";
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  size_t got = 0;
  while ((got = fread(buffer, 1, sizeof(buffer), pipe)) > 0) run.output.append(buffer, got);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return run;
}

// Two renders and a reference with halves of the same truth, as files in `dir`.
void writeBiasCase(const ScratchDir& dir) {
  const lp::Image truth = imagetest::truthImage(96, 64);
  lp::writeEXR(dir.file("a1.exr"), imagetest::noisyRender(truth, 0.05, 101));
  lp::writeEXR(dir.file("a2.exr"), imagetest::noisyRender(truth, 0.05, 102));
  const lp::Image refA = imagetest::noisyRender(truth, 0.03, 103), refB = imagetest::noisyRender(truth, 0.03, 104);
  lp::writeEXR(dir.file("ra.exr"), refA);
  lp::writeEXR(dir.file("rb.exr"), refB);
  lp::Image ref = refA;
  for (size_t i = 0; i < ref.pixels.size(); ++i) ref.pixels[i] = 0.5f * (refA.pixels[i] + refB.pixels[i]);
  lp::writeEXR(dir.file("r.exr"), ref);
}

std::string biasArguments(const ScratchDir& dir) {
  return "--bias " + dir.file("a1.exr") + " " + dir.file("a2.exr") + " --ref " + dir.file("r.exr") + " --ref-halves " +
         dir.file("ra.exr") + " " + dir.file("rb.exr");
}

}  // namespace

TEST(Lpdiff, MetricsAndErrorImage) {
  ScratchDir dir;
  lp::Image a(2, 1, 3), b(2, 1, 3);
  a.pixels = {1, 2, 3, 0, 0, 0};
  b.pixels = {1, 1, 1, 1, 0, 2};
  lp::writeEXR(dir.file("a.exr"), a);
  lp::writeEXR(dir.file("b.exr"), b);
  const ToolRun run = lpdiff(dir.file("a.exr") + " " + dir.file("b.exr") + " --error-image " + dir.file("err.exr"));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("MSE     1.6666667"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("MAE     1\n"), std::string::npos) << run.output;
  EXPECT_EQ(lp::readImage(dir.file("err.exr")).pixels, (std::vector<float>{0, 1, 2, 1, 0, 2}));
  const ToolRun help = lpdiff("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("ratio        = MSE((A1 + A2)/2, R)"), std::string::npos) << help.output;
}

TEST(Lpdiff, BiasTestExitsZeroOnPassOneOnFail) {
  ScratchDir dir;
  writeBiasCase(dir);
  const ToolRun pass = lpdiff(biasArguments(dir));
  EXPECT_EQ(pass.status, 0) << pass.output;
  EXPECT_NE(pass.output.find("result pass"), std::string::npos) << pass.output;
  const ToolRun fail = lpdiff(biasArguments(dir) + " --scale 1.02 --error-image " + dir.file("bias-err.exr"));
  EXPECT_EQ(fail.status, 1) << fail.output;
  EXPECT_NE(fail.output.find("Verdict: FAIL."), std::string::npos) << fail.output;
  EXPECT_EQ(lp::readImage(dir.file("bias-err.exr")).width, 96);
  // A looser bound lets the scaled render through on the ratio, but not on the means.
  EXPECT_EQ(lpdiff(biasArguments(dir) + " --scale 1.02 --max-ratio 1000").status, 1);
  EXPECT_EQ(lpdiff(biasArguments(dir) + " --scale 1.02 --max-ratio 1000 --mean-tol 0.05").status, 0);
}

TEST(Lpdiff, BadInputsExitTwoWithOneMessage) {
  ScratchDir dir;
  writeBiasCase(dir);
  lp::writeEXR(dir.file("small.exr"), lp::Image(4, 4));
  const std::vector<std::string> bad = {
      "",                                                        // nothing to do
      dir.file("a1.exr"),                                        // one image
      dir.file("a1.exr") + " " + dir.file("missing.exr"),        // missing file
      dir.file("a1.exr") + " " + dir.file("small.exr"),          // size mismatch
      "--frobnicate",                                            // unknown option
      biasArguments(dir) + " --block x",                         // not a number
      biasArguments(dir) + " --block 0",                         // out of range
      "--bias " + dir.file("a1.exr") + " --ref " + dir.file("r.exr"),  // one render, no halves
      dir.file("a1.exr") + " " + dir.file("a2.exr") + " --scale 2",    // bias option without --bias
  };
  for (const std::string& arguments : bad) {
    const ToolRun run = lpdiff(arguments);
    EXPECT_EQ(run.status, 2) << "lpdiff " << arguments << "\n" << run.output;
    EXPECT_EQ(run.output.rfind("lpdiff: ", 0), 0u) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  }
  // The metrics are printed before the error image fails to be written.
  const ToolRun unwritable = lpdiff(dir.file("a1.exr") + " " + dir.file("a2.exr") + " --error-image /proc/x.exr");
  EXPECT_EQ(unwritable.status, 2);
  EXPECT_NE(unwritable.output.find("lpdiff: error: cannot write image file '/proc/x.exr'"), std::string::npos)
      << unwritable.output;
}
