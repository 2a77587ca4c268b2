// Without ../shared the tests that need it skip (a developer's machine), unless
// LIGHTPATH_REQUIRE_SHARED is set: then they fail, so CI, which sets it, cannot go green by
// silently dropping every reference test. Checked on a probe test run with an empty folder as
// LIGHTPATH_SHARED; and .ci/run must set the variable and still run exactly README.md's command.
//
// Broken variants rejected: LP_REQUIRE_SHARED() ignoring the variable (the old macro):
// FailsUnderTheVariable saw exit code 0 and "[  SKIPPED ]"; .ci/run without the export:
// CiRequiresSharedAndRunsTheReadmeCommand failed.
#include "common/paths.h"
#include "common/scratch.h"
#include <gtest/gtest.h>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {

struct ProbeRun {
  int exitCode = -1;
  std::string output;
};

// The probe with the variable unset, then `assignments` (NAME=value ...) applied.
ProbeRun runProbe(const std::string& assignments) {
  const std::string cmd = "env -u LIGHTPATH_REQUIRE_SHARED " + assignments + " " + LP_SHARED_PROBE + " 2>&1";
  ProbeRun r;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(RequireShared, SkipsWithoutTheFolder) {
  const lptest::ScratchDir empty("require-shared");
  for (const std::string extra : {"", " LIGHTPATH_REQUIRE_SHARED=0", " LIGHTPATH_REQUIRE_SHARED="}) {
    const ProbeRun r = runProbe("LIGHTPATH_SHARED=" + empty.path.string() + extra);
    EXPECT_EQ(r.exitCode, 0) << extra << "\n" << r.output;
    EXPECT_TRUE(has(r.output, "[  SKIPPED ] SharedProbe.NeedsShared")) << extra << "\n" << r.output;
  }
}

TEST(RequireShared, FailsUnderTheVariable) {
  const lptest::ScratchDir empty("require-shared");
  const ProbeRun r = runProbe("LIGHTPATH_SHARED=" + empty.path.string() + " LIGHTPATH_REQUIRE_SHARED=1");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(has(r.output, "[  FAILED  ] SharedProbe.NeedsShared")) << r.output;
  EXPECT_TRUE(has(r.output, "LIGHTPATH_REQUIRE_SHARED is set")) << r.output;
}

TEST(RequireShared, PassesWithTheFolder) {
  LP_REQUIRE_SHARED();
  const ProbeRun r = runProbe("LIGHTPATH_SHARED=" + lptest::sharedDir() + " LIGHTPATH_REQUIRE_SHARED=1");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(has(r.output, "[       OK ] SharedProbe.NeedsShared")) << r.output;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The first line of the fenced block after "Build and run all tests" in README.md.
std::string readmeTestCommand() {
  std::istringstream readme(readFile(lptest::sourceDir() + "/README.md"));
  std::string line;
  bool seen = false, inBlock = false;
  while (std::getline(readme, line)) {
    if (line.rfind("Build and run all tests", 0) == 0) seen = true;
    if (!seen) continue;
    if (inBlock) return line;
    if (line.rfind("```", 0) == 0) inBlock = true;
  }
  return "";
}

TEST(RequireShared, CiRequiresSharedAndRunsTheReadmeCommand) {
  const std::string command = readmeTestCommand();
  ASSERT_FALSE(command.empty()) << "README.md has no test command";
  std::istringstream ci(readFile(lptest::sourceDir() + "/.ci/run"));
  std::string line, last;
  bool exported = false;
  while (std::getline(ci, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line == "export LIGHTPATH_REQUIRE_SHARED=1") exported = true;
    last = line;
  }
  EXPECT_TRUE(exported) << ".ci/run must export LIGHTPATH_REQUIRE_SHARED=1";
  EXPECT_EQ(last, command) << ".ci/run must end with exactly README.md's test command";
}

}  // namespace
