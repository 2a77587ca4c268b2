// Distributed rendering (docs/distributed.md), on this machine through mpirun:
//  - mpirun -np 1, 2, 3 and 4 give the image of one process bit for bit, for path, bdpt (with
//    its light image) and pcbpt (its cache built per pass), with any threads per rank;
//  - a time-limited run is an image of whole passes, equal to a --spp render of as many;
//  - Ctrl-C on the launcher writes the partial image of whole passes once;
//  - a missing mesh stops every rank with one message and a non-zero exit, without a hang,
//    also when only some ranks miss it.
// Skipped with the reason when lightpath was built without MPI or Open MPI's mpirun is missing,
// unless LIGHTPATH_REQUIRE_MPI is set (CI sets it): then they fail, so that a machine where
// cmake found no MPI cannot pass by skipping them all.
#include "common/cli_run.h"
#include "common/paths.h"
#include "common/scratch.h"
#include "core/image/exr_io.h"
#include "core/image/image.h"
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// A room with a mesh floor (the `mesh` parameter) and a sphere in it, lit by a small sphere, on a
// film of two tiles (40 wide, tiles of 32) under the default Gaussian filter: the tiles' borders
// overlap, and bdpt's and pcbpt's light images cross tiles.
const char* sceneXml = R"(<scene version="0.6.0">
  <default name="integrator" value="path"/>
  <default name="mesh" value="floor.obj"/>
  <integrator type="$integrator"/>
  <sensor type="perspective">
    <float name="fov" value="60"/>
    <transform name="toWorld"><lookat origin="0, 0.2, 3.5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="4"/></sampler>
    <film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="24"/></film>
  </sensor>
  <shape type="obj"><string name="filename" value="$mesh"/></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="2"/><translate z="-1"/></transform></shape>
  <shape type="sphere"><point name="center" x="0.3" y="-0.5" z="0"/><float name="radius" value="0.5"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf></shape>
  <shape type="sphere"><point name="center" x="-0.6" y="0.8" z="0.3"/><float name="radius" value="0.15"/>
    <emitter type="area"><rgb name="radiance" value="30"/></emitter></shape>
</scene>
)";
// The floor, y = -1, facing up.
const char* floorObj = "v -2 -1 -2\nv 2 -1 -2\nv 2 -1 2\nv -2 -1 2\nf 1 4 3\nf 1 3 2\n";

std::string lookup(const lp::ImageMetadata& md, const std::string& key) {
  for (const auto& [k, v] : md)
    if (k == key) return v;
  return "<absent>";
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool sameBits(const lp::Image& a, const lp::Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

// $LIGHTPATH_MPIRUN, else mpirun on PATH; empty when there is none.
std::string findMpirun() {
  if (const char* env = std::getenv("LIGHTPATH_MPIRUN"); env && *env) return env;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / "mpirun").c_str(), X_OK) == 0) return (fs::path(dir) / "mpirun").string();
  return "";
}

bool mpiRequired() {
  const char* v = std::getenv("LIGHTPATH_REQUIRE_MPI");
  return v && *v && std::string(v) != "0";
}

// Skips with `why`, or fails with it where MPI is required.
#define SKIP_OR_FAIL_WITHOUT_MPI(why)                                         \
  do {                                                                        \
    if (mpiRequired()) FAIL() << why << " (LIGHTPATH_REQUIRE_MPI is set)";    \
    GTEST_SKIP() << why;                                                      \
  } while (0)

class Distributed : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!LIGHTPATH_TEST_HAVE_MPI) SKIP_OR_FAIL_WITHOUT_MPI("lightpath was built without MPI (LIGHTPATH_MPI=OFF or no MPI found)");
    mpirun_ = findMpirun();
    if (mpirun_.empty()) SKIP_OR_FAIL_WITHOUT_MPI("mpirun not found on PATH (Debian: openmpi-bin)");
    if (lptest::runLightpathCommand(mpirun_ + " --version").output.find("Open MPI") == std::string::npos)
      SKIP_OR_FAIL_WITHOUT_MPI(mpirun_ + " is not Open MPI's mpirun (these tests use its options)");
    dir_ = std::make_unique<lptest::ScratchDir>("distributed");
    scene_ = dir_->write("room.xml", sceneXml);
    dir_->write("floor.obj", floorObj);
  }
  // lightpath on `ranks` ranks of this machine, in the scratch folder. As root (CI containers)
  // Open MPI wants --allow-run-as-root; more ranks than cores, --oversubscribe; no binding, so
  // that -p alone sets the threads; no single-copy transport, which containers often forbid
  // (ptrace). `timeout` turns a hang into exit code 124 instead of a stuck test.
  std::string mpirunLine(int ranks, const std::string& args) const {
    return mpirun_ + " --allow-run-as-root --oversubscribe --bind-to none"
                     " --mca btl_vader_single_copy_mechanism none -np " + std::to_string(ranks) + " " +
           lptest::lightpathExe() + " " + args;
  }
  lptest::CliRun mpirun(int ranks, const std::string& args, const std::string& timeout = "120") {
    return lptest::runLightpathCommand("cd '" + dir_->path.string() + "' && timeout " + timeout + " " +
                                       mpirunLine(ranks, args));
  }
  lptest::CliRun plain(const std::string& args) { return lptest::runLightpath(args, dir_->path.string()); }
  std::string file(const std::string& name) const { return dir_->file(name); }

  std::string mpirun_, scene_;
  std::unique_ptr<lptest::ScratchDir> dir_;
};

class EveryRankCount : public Distributed, public ::testing::WithParamInterface<const char*> {};

TEST_P(EveryRankCount, GivesTheImageOfOneProcessBitForBit) {
  const std::string integrator = GetParam();
  // 5 passes: 4 ranks get 2, 1, 1, 1 of them, 3 ranks 2, 2, 1 (rounds that the sample count ends
  // inside).
  const std::string common = "-q --spp 5 --seed 7 -D integrator=" + integrator + " room.xml";
  const lptest::CliRun ref = plain("-p 2 -o one.exr " + common);
  ASSERT_EQ(ref.exitCode, 0) << ref.output;
  const lp::Image one = lp::readImage(file("one.exr"));
  for (int ranks = 1; ranks <= 4; ++ranks) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const std::string out = "np" + std::to_string(ranks) + ".exr";
    // Threads per rank vary too: 2 with 2 ranks, 1 otherwise.
    const lptest::CliRun run = mpirun(ranks, std::string("-p ") + (ranks == 2 ? "2" : "1") + " -o " + out + " " + common);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(sameBits(lp::readImage(file(out)), one)) << integrator << " on " << ranks << " ranks";
    const lp::ImageMetadata md = lp::readEXRMetadata(file(out));
    EXPECT_EQ(lookup(md, "lightpath.ranks"), std::to_string(ranks));
    EXPECT_EQ(lookup(md, "lightpath.spp"), "5");
  }
  // The single process records its one rank too.
  EXPECT_EQ(lookup(lp::readEXRMetadata(file("one.exr")), "lightpath.ranks"), "1");
}

INSTANTIATE_TEST_SUITE_P(Integrators, EveryRankCount, ::testing::Values("path", "bdpt", "pcbpt"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

TEST_F(Distributed, OnlyRankZeroPrintsAndTheStatisticsNameTheRanks) {
  const lptest::CliRun run = mpirun(3, "-z -p 1 --spp 4 -o s.exr room.xml");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(count(run.output, "Statistics:"), 1u) << run.output;
  EXPECT_EQ(count(run.output, "Rendering "), 1u) << run.output;
  EXPECT_NE(run.output.find("ranks x threads     3 x 1\n"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("passes per rank     2, 1, 1\n"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("reduction time      "), std::string::npos) << run.output;
}

TEST_F(Distributed, TimeLimitGivesAnImageOfWholePasses) {
  const lptest::CliRun run = mpirun(2, "-q -p 1 --time-limit 0.5 --seed 3 -o timed.exr room.xml");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const lp::ImageMetadata md = lp::readEXRMetadata(file("timed.exr"));
  const std::string spp = lookup(md, "lightpath.spp");
  std::printf("  --time-limit 0.5 on 2 ranks rendered %s passes\n", spp.c_str());
  ASSERT_GE(std::stoll(spp), 2);
  // The ranks stop together after a round: every rank rendered as many passes.
  EXPECT_EQ(std::stoll(spp) % 2, 0);
  EXPECT_EQ(lookup(md, "lightpath.sampler"), "independent[sampleCount=" + spp + ", seed=3]");
  EXPECT_EQ(lookup(md, "lightpath.interrupted"), "false");
  // Whole passes: the image of a --spp render of as many, on one process.
  const lptest::CliRun fixed = plain("-q -p 2 --spp " + spp + " --seed 3 -o fixed.exr room.xml");
  ASSERT_EQ(fixed.exitCode, 0) << fixed.output;
  EXPECT_TRUE(sameBits(lp::readImage(file("timed.exr")), lp::readImage(file("fixed.exr"))));
}

TEST_F(Distributed, InterruptingTheLauncherWritesThePartialImageOnce) {
  // SIGINT to mpirun (it passes SIGTERM on to the ranks) of a render of 10^6 passes, sent once
  // rank 0 has written a first intermediate image (-r), so after whole passes however slowly the
  // machine starts the ranks; `timeout -k` ends the test if anything hangs.
  const std::string script = dir_->write(
      "interrupt.sh", mpirunLine(2, "-z -p 1 -r 0.2 --spp 1000000 --seed 5 -o int.exr room.xml") +
                          " &\nlauncher=$!\n"
                          "for i in $(seq 1200); do [ -f int.exr ] && break; sleep 0.1; done\n"
                          "sleep 0.5\nkill -INT $launcher\nwait $launcher\n");
  const lptest::CliRun run =
      lptest::runLightpathCommand("cd '" + dir_->path.string() + "' && timeout -k 10 180 sh " + script);
  EXPECT_NE(run.exitCode, 124) << "the ranks hung: " << run.output;
  EXPECT_NE(run.exitCode, 0) << run.output;
  EXPECT_EQ(count(run.output, "the partial image was written"), 1u) << run.output;
  ASSERT_TRUE(fs::exists(file("int.exr"))) << run.output;
  const lp::ImageMetadata md = lp::readEXRMetadata(file("int.exr"));
  EXPECT_EQ(lookup(md, "lightpath.interrupted"), "true");
  const std::string spp = lookup(md, "lightpath.spp");
  std::printf("  interrupted after %s passes\n", spp.c_str());
  ASSERT_GE(std::stoll(spp), 1);
  // Whole passes, the first ones: a --spp render of as many gives the same image.
  const lptest::CliRun fixed = plain("-q -p 2 --spp " + spp + " --seed 5 -o fixed.exr room.xml");
  ASSERT_EQ(fixed.exitCode, 0) << fixed.output;
  EXPECT_TRUE(sameBits(lp::readImage(file("int.exr")), lp::readImage(file("fixed.exr"))));
}

TEST_F(Distributed, AMissingMeshStopsEveryRankWithOneMessage) {
  const lptest::CliRun run = mpirun(3, "-p 1 -D mesh=nowhere.obj -o m.exr room.xml", "60");
  EXPECT_NE(run.exitCode, 0) << run.output;
  EXPECT_NE(run.exitCode, 124) << "the ranks hung: " << run.output;
  EXPECT_FALSE(run.crashed) << run.output;
  EXPECT_EQ(count(run.output, "room.xml:11:"), 1u) << run.output;  // file:line of the <string filename>
  EXPECT_EQ(count(run.output, "file not found: nowhere.obj"), 1u) << run.output;
  EXPECT_NE(run.output.find("3 of 3 ranks failed; the report above is rank 0's"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(file("m.exr")));
}

TEST_F(Distributed, AMeshMissingOnSomeRanksStopsThemAll) {
  // Rank 0 finds the mesh, ranks 1 and 2 do not (as on nodes without the file): rank 0 must
  // not wait for them in the render, and rank 1 reports.
  const std::string exe = lptest::lightpathExe();
  const lptest::CliRun run =
      mpirun(1, "-p 1 -o m.exr room.xml : -np 2 " + exe + " -p 1 -D mesh=nowhere.obj -o m.exr room.xml", "60");
  EXPECT_NE(run.exitCode, 0) << run.output;
  EXPECT_NE(run.exitCode, 124) << "the ranks hung: " << run.output;
  EXPECT_EQ(count(run.output, "file not found: nowhere.obj"), 1u) << run.output;
  EXPECT_NE(run.output.find("lightpath: rank 1 of 3 on "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("2 of 3 ranks failed; the report above is rank 1's"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(file("m.exr")));
}

}  // namespace
