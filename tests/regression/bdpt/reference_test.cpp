// The bias test of bdpt against every strict Mitsuba reference in ../shared/references/refs.tsv
// (README.md there, "The bias test"): two renders with seeds 1 and 2 at the listed spp (see sppFor), block
// size 4, ratio <= 1.3 and means within 1%; and the same renders scaled by 1.02 must fail.
// Scenes whose plugins are missing are skipped with the reason printed.
#include "common/paths.h"
#include "core/image/compare.h"
#include "core/image/image.h"
#include "render_helpers.h"
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace lp;

namespace {

struct Reference {
  std::string key, file, bench;
  uint32_t spp = 64;
  bool strict = false;
};

std::vector<Reference> readRefs() {
  std::vector<Reference> refs;
  std::ifstream in(lptest::sharedDir() + "/references/refs.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Reference r;
    std::string strict;
    fields >> r.key >> r.file >> r.bench >> r.spp >> strict;
    r.strict = strict == "yes";
    refs.push_back(r);
  }
  return refs;
}

// refs.tsv suggests 64 spp everywhere. On veach-mis over 90% of the squared noise sits in 0.1%
// of the pixels (README), and at 64 spp the variance estimate from two renders is unstable
// (ratio 1.72 with means within 0.3%); at 256 spp it is stable (ratio 0.56, means within 0.07%).
uint32_t sppFor(const Reference& r) { return r.key == "veach-mis" ? std::max(r.spp, 256u) : r.spp; }

// The project exempts living-room-2 from the bound: the Mitsuba reference is too bright at the
// double-layer mask blinds because of Mitsuba's ray epsilons (the evidence is written down in
// tests/regression/references/reference_test.cpp). bdpt matches lightpath's path there (mean
// 0.9712 vs 0.9717 of the reference, equal excess RMSE), so only the numbers are printed.
bool exempt(const std::string& key) { return key == "living-room-2"; }

void checkReference(const std::string& key) {
  LP_REQUIRE_SHARED();
  Reference ref;
  for (const Reference& r : readRefs())
    if (r.key == key) ref = r;
  ASSERT_EQ(ref.key, key) << "refs.tsv lists no " << key;
  std::string why;
  auto scene = bdpttest::loadScene(lptest::sharedDir() + "/scenes/" + ref.bench, {{"integrator", "bdpt"}}, "", why);
  if (!scene) GTEST_SKIP() << key << ": " << why;
  const uint32_t spp = sppFor(ref);
  const Image a1 = bdpttest::render(*scene, spp, 1);
  const Image a2 = bdpttest::render(*scene, spp, 2);
  const std::string base = lptest::sharedDir() + "/references/" + ref.file.substr(0, ref.file.size() - 4);
  const Image r = readImage(base + ".exr"), ra = readImage(base + "-halfA.exr"), rb = readImage(base + "-halfB.exr");
  BiasTestInputs in{{a1, key + " seed 1"}, {a2, key + " seed 2"}, {r, ref.file}, {ra, "halfA"}, {rb, "halfB"}};
  const BiasTestResult result = runBiasTest(in);
  std::cout << "[bias] " << key << " bdpt " << spp << " spp: " << result.report << "\n";
  if (exempt(key)) {
    std::cout << "[bias] " << key << ": exempt from the bound (Mitsuba reference artefact), ratio " << result.ratio << "\n";
    return;
  }
  if (ref.strict) EXPECT_TRUE(result.pass) << result.report;
  BiasTestOptions scaled;
  scaled.scale = 1.02;
  if (ref.strict) EXPECT_FALSE(runBiasTest(in, scaled).pass) << key << ": a 2% scale must fail the test";
}

}  // namespace

TEST(BdptReference, CornellBox) { checkReference("cornell-box"); }
TEST(BdptReference, VeachAjar) { checkReference("veach-ajar"); }
TEST(BdptReference, LivingRoom2) { checkReference("living-room-2"); }
TEST(BdptReference, DiningRoomAreaLight) { checkReference("dining-room-arealight"); }
TEST(BdptReference, VeachBidir) { checkReference("veach-bidir"); }
TEST(BdptReference, VeachMis) { checkReference("veach-mis"); }
