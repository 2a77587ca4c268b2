// Every strict reference of ../shared/references against renders of ours. Where refs-path.tsv
// has a row, Mitsuba's path-tracer reference supersedes the bdpt one of refs.tsv (the shared
// README shows Mitsuba's bdpt wrong there: the sunsky dining room, living-room-2).
//
// Per case two seed groups (seeds 1-8 and 9-16) of eight independent renders at a quarter of the
// case's spp each, each group judged by the standardised block test (metrics/block_test.h: block
// ratio <= 1.15, channel means within 1% or within three standard errors of the renders' own
// spread); an unbiased renderer passes both. The README pair test (ratio <= 1.3 of two image-wide
// MSEs) is printed beside it for the group's two halves.
//
// The test's teeth, for every case and group: the renders scaled by 1.02 must fail the test
// (mustSeeScale states the one case where the noise hides 2%). For a scene whose image mean is
// well measured that is the 1% mean bound's doing; the scale that the block ratio alone sees,
// which is what catches a local bias, is printed per case (docs/bdpt.md, docs/pcbpt.md).
#include "common/integrators.h"
#include "common/render.h"
#include "metrics/block_test.h"
#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace {

struct RefCase {
  std::string integrator, key;
  uint32_t spp;
  std::string label;  // the integrator variant's test name (integrators.h)
  std::vector<std::pair<std::string, std::string>> params;
};

std::ostream& operator<<(std::ostream& os, const RefCase& c) { return os << c.label << "/" << c.key; }

struct RefRow {
  std::string reference, bench;
  bool strict = true;
};

// Reads the row for `key` from one list of references.
bool findRowIn(const std::string& list, const std::string& key, RefRow& row) {
  std::ifstream f(lptest::sharedDir() + "/references/" + list);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cols(line);
    std::string k, ref, bench, spp, strict;
    std::getline(cols, k, '\t');
    std::getline(cols, ref, '\t');
    std::getline(cols, bench, '\t');
    std::getline(cols, spp, '\t');
    std::getline(cols, strict, '\t');
    if (k != key) continue;
    row.reference = ref.substr(0, ref.size() - 4);  // without ".exr"
    row.bench = bench;
    row.strict = strict != "no";
    return true;
  }
  return false;
}
// The reference a case is judged against: refs-path.tsv's where it has one, else refs.tsv's.
bool findRow(const std::string& key, RefRow& row) {
  return findRowIn("refs-path.tsv", key, row) || findRowIn("refs.tsv", key, row);
}

// A pixel rectangle of a bench image.
struct Mask {
  int x0, y0, x1, y1;  // half-open
};

// References that are exempt from the bound for a documented reason (besides a "strict = no"
// row). living-room-2: neither Mitsuba reference can judge it at 4x4 blocks. Its bdpt reference
// is brighter than physics allows where the roller blinds hang (closed slabs of two mask layers
// about 0.25 mm apart; Mitsuba 0.6's BDPT stops connection rays at (1 - 1e-3) of their length and
// starts rays 1e-4 x |position| off the surface, so connections into the slab skip the front
// layer and see the slab's lossless inside: the blinds at ~4.7 where 0.978-opaque layers allow
// ~1, the room 3% brighter). Its path reference (refs-path.tsv) is 0.28% brighter than ours in
// the mean, growing with path length (0.06% at maxDepth 2, 0.13% at 5), which 4x4 blocks at
// 2 x 512 spp see (ratios 1.6). The cause is Mitsuba's data file for roughplastic's GGX
// interior diffuse transmittance, 0.36% low (tests/stat/rough/ggx_interior_transmittance_test:
// 10 standard errors below an independent Monte Carlo estimate, which ours matches): the
// scene's "WhitePaint" (GGX roughplastic, diffuse 1, nonlinear, 21 shapes) then reflects 0.37%
// more per bounce in Mitsuba. With our value scaled to Mitsuba's in an experiment the means came
// to 0.9994. Not texture filtering, as first thought: Mitsuba's own render with every texture
// bilinear equals its trilinear reference (16x16 ratio 0.99, means to 1e-5), and textures
// replaced by their mean colour in both renderers leave the 0.28% (docs/pcbpt.md). lightpath's
// path and bdpt agree with each other, and with Bitterli's independent Tungsten render of the
// scene to about 1% outside the missing radiator (checked below, where Mitsuba's bdpt reference must fail the same check). The
// numbers against the path reference are printed.
const char* exemption(const std::string& key) {
  if (key == "living-room-2")
    return "Mitsuba's bdpt reference is wrong at the blinds and its path reference is 0.28% bright from its "
           "GGX roughplastic table, see the comment above";
  return nullptr;
}

// An exempt reference's second opinion: the scene folder's TungstenRender.exr (Bitterli's render
// of the original scene at 4x the bench resolution, box-downsampled here). Compared over blocks
// of 40x30 bench pixels, leaving out the blocks where the original scene has a shape that ours
// lacks (living-room-2: Mesh130, the radiator at about x 268..292, y 112..168 of 320x180, is
// absent from scene.xml; ours is 5-15% brighter there): the block-aligned rectangle x >= 240,
// y >= 90 is left out. Pass: every other block's channel sum within
// 4% of Tungsten's, and their total within 1%. Measured on the test's two 64-spp renders: path
// total 1.0025, worst block 1.024; bdpt 1.0022, 1.021; Mitsuba's reference total 1.033, worst
// block 1.175 (at the blinds), so it fails the check that lightpath passes.
// The 4% per block was set for 64 spp or more; pcbpt's 16 (a group of 8 x 4, what CI affords)
// leave noise of that size in a 40 x 30 block (measured: total 1.0066, worst block 1.050), so an
// exempt case under this spp is skipped without rendering.
constexpr uint32_t kTungstenSpp = 64;
struct TungstenCheck {
  int blockW = 40, blockH = 30;
  Mask missingShape{0, 0, 0, 0};  // blocks touching it are left out
};
bool tungstenCheckFor(const std::string& key, TungstenCheck& check) {
  if (key != "living-room-2") return false;
  check.missingShape = {240, 90, 320, 180};
  return true;
}
struct TungstenResult {
  double worstBlock = 0, total = 0;  // ratios to Tungsten
  bool pass = false;
};
TungstenResult compareWithTungsten(const lp::Image& image, const lp::Image& tungstenFull, const TungstenCheck& check) {
  const lp::Image tungsten = lp::blockAverage(tungstenFull, tungstenFull.width / image.width);
  if (tungsten.width != image.width || tungsten.height != image.height)
    throw std::runtime_error("TungstenRender.exr is not a multiple of the bench resolution");
  TungstenResult r;
  double sumOurs = 0, sumTungsten = 0, worst = 1.0;
  for (int by = 0; by + check.blockH <= image.height; by += check.blockH)
    for (int bx = 0; bx + check.blockW <= image.width; bx += check.blockW) {
      const Mask& m = check.missingShape;
      if (bx < m.x1 && bx + check.blockW > m.x0 && by < m.y1 && by + check.blockH > m.y0) continue;
      double a = 0, t = 0;
      for (int y = by; y < by + check.blockH; ++y)
        for (int x = bx; x < bx + check.blockW; ++x)
          for (int c = 0; c < 3; ++c) {
            a += image.at(x, y, c);
            t += tungsten.at(x, y, c);
          }
      sumOurs += a;
      sumTungsten += t;
      if (std::abs(a / t - 1.0) > std::abs(worst - 1.0)) worst = a / t;
    }
  r.worstBlock = worst;
  r.total = sumOurs / sumTungsten;
  r.pass = std::abs(worst - 1.0) <= 0.04 && std::abs(r.total - 1.0) <= 0.01;
  return r;
}

// Pixel rectangles where a reference is known to be wrong, blanked (set to zero) in all five
// images before the test, so the rest of the image is still held to the strict bound.
// veach-bidir, the small tilted lamp (x 192..223, y 88..119): Mitsuba 0.6's BDPT leaks light
// through the lamp's zero-thickness wall in its light-tracing (t = 1) connections, whose
// visibility rays stop (1 - 1e-3) of the way, i.e. 19 mm short of an interior vertex 19 m from the
// camera. Counting, per pixel, the camera rays that cross the wall within that last 0.1% and
// adding the lamp's interior radiance predicts the reference (10.80 vs 10.81 at pixel 208,100;
// 10.33 vs 10.38 at 209,102); lightpath and Bitterli's Tungsten render agree there (0.37 vs 0.39)
// and show no rim.
std::vector<Mask> knownReferenceDefects(const std::string& key) {
  if (key == "veach-bidir") return {{192, 88, 224, 120}};
  return {};
}
// Pixels that no two renders at test spp can estimate, blanked like the defects above and
// checked instead by their own test (highlight_test.cpp). veach-bidir, pixels 148,146 and
// 149,146: the glass egg's mirror image of the small lamp (radiance 12048) covers 5.3% and 0.8%
// of them; a camera path reaches the lamp there with probability 0.3% and 0.045% per sample (the
// Fresnel reflection, F ~ 0.06, is chosen in proportion to F) and then carries 12048 / spp, and
// only the s = 0 strategy can make this path (the egg is a delta vertex), so bdpt is no better
// than path. Their 4x4 block then holds 80-96% of the numerator and 90% of sigma_ref^2 of the
// whole image: the two renders see no hit at all with probability (1 - 0.003)^(2 spp) (68% at
// 64 spp, 21% at 256), and the ratio becomes ~4.7 without any bias (bdpt at 256 spp, seeds 3/4
// and 5/6: 4.69 and 4.78; seeds 1/2: 0.53). With the two pixels blanked: 1.10, 1.02, 0.97 (and
// 1.12, 1.08 at 64 spp, seeds 1/2 and 3/4). highlight_test.cpp shows that both pixels' means
// equal a deterministic quadrature of that path (37.2 and 5.5) within 4 standard errors;
// Mitsuba's reference has 30.7 (halves 24.9, 36.5) and 12.8 (halves 1.5, 24.2), Tungsten 32.2
// and 9.3.
std::vector<Mask> unsampledHighlights(const std::string& key) {
  if (key == "veach-bidir") return {{148, 146, 150, 147}};
  return {};
}
std::vector<Mask> blankedRegions(const std::string& key) {
  std::vector<Mask> masks = knownReferenceDefects(key);
  for (const Mask& m : unsampledHighlights(key)) masks.push_back(m);
  return masks;
}

lp::Image blanked(const lp::Image& img, const std::vector<Mask>& masks) {
  lp::Image out = img;
  for (const Mask& m : masks)
    for (int y = m.y0; y < std::min(m.y1, out.height); ++y)
      for (int x = m.x0; x < std::min(m.x1, out.width); ++x)
        for (int ch = 0; ch < out.channels; ++ch) out.at(x, y, ch) = 0.f;
  return out;
}

class ReferenceTest : public ::testing::TestWithParam<RefCase> {};

// One group: kRenders independent renders of a quarter of the case's spp each (two groups cost
// what two pairs of full-spp renders cost), judged by the block test (metrics/block_test.h),
// with the README's pair test printed beside it for the two halves of the group.
constexpr int kRenders = 8;
struct GroupOutcome {
  lp::BlockTestResult result, scaled;
  double smallestSeenScale = 0;  // the first of kProbeScales at which the test fails (0: none)
  double ratioSeenScale = 0;     // the first at which the block ratio alone fails (0: none)
  lp::Image average;
};

// The scales at which the block ratio alone is probed, to state what the test can see.
const double kProbeScales[] = {1.005, 1.01, 1.02, 1.03, 1.05, 1.1, 1.2, 1.5};

lp::Image meanOf(const std::vector<lp::Image>& images, size_t from, size_t to) {
  lp::Image out = images[from];
  for (size_t i = from + 1; i < to; ++i)
    for (size_t k = 0; k < out.pixels.size(); ++k) out.pixels[k] += images[i].pixels[k];
  for (float& v : out.pixels) v /= float(to - from);
  return out;
}

GroupOutcome judgeGroup(const RefCase& c, const lptest::Reference& ref, lptest::RenderRequest r, uint64_t firstSeed) {
  std::vector<uint64_t> seeds;
  for (int i = 0; i < kRenders; ++i) seeds.push_back(firstSeed + uint64_t(i));
  r.spp = std::max(1u, c.spp / 4);
  const std::vector<lp::RenderResult> results = lptest::renderSeeds(r, seeds);
  const std::string group = " seeds " + std::to_string(firstSeed) + ".." + std::to_string(firstSeed + kRenders - 1);
  std::vector<lp::Image> images;
  double seconds = 0;
  for (const lp::RenderResult& result : results) {
    images.push_back(result.image);
    seconds += result.seconds;
  }
  GroupOutcome out;
  out.average = meanOf(images, 0, images.size());
  lptest::Reference judged = ref;
  if (const auto masks = blankedRegions(c.key); !masks.empty()) {
    std::cout << c << group << " over the whole image: "
              << lp::runBlockTest(images, ref.full, ref.halfA, ref.halfB).report << "\n";
    for (lp::Image& image : images) image = blanked(image, masks);
    judged = {blanked(ref.full, masks), blanked(ref.halfA, masks), blanked(ref.halfB, masks)};
    std::cout << c << group << " without the reference's known defect and the unsampled highlight (" << masks.size()
              << " rectangle(s) blanked):\n";
  }
  out.result = lp::runBlockTest(images, judged.full, judged.halfA, judged.halfB);
  for (double scale : kProbeScales) {
    lp::BlockTestOptions probe;
    probe.scale = scale;
    const lp::BlockTestResult p = lp::runBlockTest(images, judged.full, judged.halfA, judged.halfB, probe);
    if (scale == 1.02) out.scaled = p;  // the 2%, one of the probes
    if (!p.pass && out.smallestSeenScale == 0) out.smallestSeenScale = scale;
    if (!p.ratioPass && out.ratioSeenScale == 0) out.ratioSeenScale = scale;
  }
  const lp::BiasTestResult pair =
      lptest::biasTest(meanOf(images, 0, kRenders / 2), meanOf(images, kRenders / 2, kRenders), judged);
  std::cout << c << group << ", " << kRenders << " x " << r.spp << " spp (" << seconds << " s): " << out.result.report
            << "\n"
            << c << group << " scaled by 1.02: ratio " << out.scaled.ratio << ", verdict "
            << (out.scaled.pass ? "pass" : "fail") << "; the test first fails at scale " << out.smallestSeenScale
            << ", the block ratio alone at " << out.ratioSeenScale
            << "\n"
            << c << group << " (README pair test of the group's two halves, for comparison: ratio " << pair.ratio
            << ")\n";
  EXPECT_EQ(out.result.nonFiniteValues, 0u);
  return out;
}

double mustSeeScale(const std::string& integrator, const std::string& key);  // below, beside the spp

// An exempt reference: the group's numbers printed, and the second opinion (Tungsten) held.
void checkExemptCase(const RefCase& c, const GroupOutcome& group, const char* why) {
  if (TungstenCheck check; tungstenCheckFor(c.key, check)) {
    RefRow bdptRow;
    ASSERT_TRUE(findRowIn("refs.tsv", c.key, bdptRow));
    const lp::Image tungsten = lp::readImage(lptest::sharedDir() + "/scenes/" + c.key + "/TungstenRender.exr");
    const TungstenResult ours = compareWithTungsten(group.average, tungsten, check);
    const TungstenResult mitsuba = compareWithTungsten(lptest::loadReference(bdptRow.reference).full, tungsten, check);
    std::cout << c << " against Tungsten (40x30 blocks, the missing shape left out): ours total " << ours.total
              << ", worst block " << ours.worstBlock << "; Mitsuba's bdpt reference total " << mitsuba.total
              << ", worst block " << mitsuba.worstBlock << "\n";
    EXPECT_FALSE(mitsuba.pass) << "the exemption rests on Mitsuba's bdpt reference disagreeing with Tungsten";
    EXPECT_TRUE(ours.pass) << "lightpath must agree with Tungsten where the reference is exempt";
  }
  if (::testing::Test::HasFailure()) return;
  std::cout << c << ": block ratio " << group.result.ratio << ", mean ratios " << group.result.meanRatio[0] << " "
            << group.result.meanRatio[1] << " " << group.result.meanRatio[2] << "\n";
  GTEST_SKIP() << why << "; measured block ratio " << group.result.ratio;
}

TEST_P(ReferenceTest, BiasTestAgainstMitsuba) {
  LP_REQUIRE_SHARED();
  const RefCase& c = GetParam();
  RefRow row;
  ASSERT_TRUE(findRow(c.key, row)) << c.key << " is in neither refs-path.tsv nor refs.tsv";
  std::cout << c << " against " << row.reference << "\n";
  const lptest::Reference ref = lptest::loadReference(row.reference);
  lptest::RenderRequest r;
  r.scene = lptest::sharedDir() + "/scenes/" + row.bench;
  r.integrator = c.integrator;
  r.params = c.params;
  r.spp = c.spp;
  if (const char* why = exemption(c.key); why && c.spp < kTungstenSpp) {
    // Its one group could only print numbers (the Tungsten check needs kTungstenSpp): rendering
    // it would cost CI minutes for a test that asserts nothing about our image.
    GTEST_SKIP() << why << "; at " << c.spp << " spp (under " << kTungstenSpp
                 << ") the Tungsten check cannot judge this integrator, so the case is not rendered";
  }
  const GroupOutcome first = judgeGroup(c, ref, r, 1);
  if (const char* why = exemption(c.key)) {
    // An exempt case gets one group: its numbers are printed and its second opinion checked.
    checkExemptCase(c, first, why);
    return;
  }
  const GroupOutcome second = judgeGroup(c, ref, r, 1 + kRenders);
  if (!row.strict) {
    std::cout << c << ": exempt from the bound (strict = no): ratios " << first.result.ratio << ", "
              << second.result.ratio << "\n";
    return;
  }
  const double mustSee = mustSeeScale(c.integrator, c.key);
  for (const GroupOutcome* g : {&first, &second}) {
    EXPECT_TRUE(g->result.pass) << g->result.report;
    EXPECT_GT(g->smallestSeenScale, 0.0) << "no probed scale up to 1.5 fails the test";
    EXPECT_LE(g->smallestSeenScale, mustSee) << "the renders scaled by " << mustSee << " must fail the test";
  }
}

// The bench scenes and their spp for every integrator of tests/common/integrators.h.
struct BenchScene {
  std::string key;
  uint32_t spp;
};
const std::vector<BenchScene>& benchScenes() {
  static const std::vector<BenchScene> scenes = {
      {"cornell-box", 64},
      {"veach-mis", 128},   // path sees 0.5% here
      {"veach-bidir", 64},
      {"veach-ajar", 64},
      {"living-room-2", 64},
      {"dining-room-arealight", 64},
      {"dining-room", 64},
  };
  return scenes;
}
// Where one integrator needs more samples than the scene's spp, or can do with fewer. The spp
// is split into two seed groups of kRenders renders of spp / 4 each. pcbpt takes a quarter of
// bdpt's spp: its pass costs about four of bdpt's (docs/pcbpt.md). Every strict case must still
// see 2% in both groups (the 1.02-scaled renders fail, checked below). To keep CI within 30
// minutes the spp were halved where the test saw 1% with room to spare: bdpt on veach-mis (128
// -> 64) and path and bdpt on both dining rooms (64 -> 32) still see 1% at these, except bdpt on
// the area-light dining room's first group, which sees 2% (every case's seeds are fixed, so that
// is what CI sees); path on veach-ajar (256 -> 128: block ratios 0.99 and 1.04, channel means
// within 0.2%, the 1.01-scaled renders fail). path on veach-bidir keeps 256: at 128 its second
// group's block ratio rose to 1.13 (1.03 at 256), too near the bound. living-room-2 keeps 64,
// which its Tungsten check needs.
uint32_t sppFor(const std::string& integrator, const BenchScene& scene) {
  if (integrator == "path" && scene.key == "veach-bidir") return 256;
  if (integrator == "path" && scene.key == "veach-ajar") return 128;
  const bool diningRoom = scene.key == "dining-room" || scene.key == "dining-room-arealight";
  if (integrator == "path") return diningRoom ? 32 : scene.spp;
  // bdpt sees 1% or less at these (1.005-1.01 on the Cornell box at 32 spp, veach-mis at 64).
  uint32_t spp = scene.spp;
  if (scene.key == "cornell-box" || scene.key == "veach-bidir") spp = 32;
  if (integrator == "bdpt" && (diningRoom || scene.key == "veach-mis")) return spp / 2;
  return integrator == "pcbpt" ? std::max(16u, spp / 4) : spp;
}

// The scale that must fail the test in both seed groups: 1.02 ("the 1.02-scaled render must
// fail"), except where the noise at the spp CI affords hides 2%: pcbpt on veach-ajar at 16 spp,
// whose image mean varies by about 3% from one group of 32 passes to the next (each pass's
// cache decides how much of the light through the door the connections find).
double mustSeeScale(const std::string& integrator, const std::string& key) {
  if (integrator == "pcbpt" && key == "veach-ajar") return 1.2;
  return 1.02;
}

std::vector<RefCase> cases() {
  std::vector<RefCase> out;
  for (const lptest::IntegratorUnderTest& integrator : lptest::integratorsUnderTest())
    for (const BenchScene& scene : integrator.againstReferences ? benchScenes() : std::vector<BenchScene>{}) {
      const auto& only = integrator.referenceScenes;
      if (!only.empty() && std::find(only.begin(), only.end(), scene.key) == only.end()) continue;
      out.push_back({integrator.name, scene.key, sppFor(integrator.name, scene), integrator.testName(), integrator.params});
    }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Shared, ReferenceTest, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<RefCase>& info) {
                           std::string name = info.param.label + "_" + info.param.key;
                           for (char& ch : name)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
