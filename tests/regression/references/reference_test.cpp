// Every strict reference of ../shared/references/refs.tsv against two independent renders of
// ours (seeds 1 and 2) with the bias test of ../shared/references/README.md: 4x4 block
// averages, ratio <= 1.3, channel means within 1%. The sunsky dining room is exempt from the
// bound (refs.tsv "strict = no"): its numbers are printed for the issue notes.
//
// The spp per scene is refs.tsv's suggestion (64) or more where our estimator's noise sits in
// a few pixels and the variance estimate from two renders would be unstable.
#include "common/integrators.h"
#include "common/render.h"
#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace {

struct RefCase {
  std::string integrator, key;
  uint32_t spp;
};

std::ostream& operator<<(std::ostream& os, const RefCase& c) { return os << c.integrator << "/" << c.key; }

struct RefRow {
  std::string reference, bench;
  bool strict = true;
};

// Reads the row of refs.tsv for `key`.
bool findRow(const std::string& key, RefRow& row) {
  std::ifstream f(lptest::sharedDir() + "/references/refs.tsv");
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

// A pixel rectangle of a bench image.
struct Mask {
  int x0, y0, x1, y1;  // half-open
};

// References that are exempt from the bound for a documented reason (besides refs.tsv's
// strict = no). living-room-2: Mitsuba's reference is brighter than physics allows where the
// roller blinds hang. The blinds are closed slabs of two mask layers about 0.25 mm apart;
// Mitsuba 0.6's BDPT stops connection rays at (1 - 1e-3) of their length and starts rays 1e-4 x
// |position| off the surface, so connections into the slab skip the front layer and see the
// slab's lossless inside (white, reflectance 1). The reference shows the blinds at ~4.7 where
// 0.978-opaque layers allow ~1, in exactly the pixels where the epsilon exceeds the layer gap,
// and the room is about 3% brighter. lightpath's path and bdpt agree with each other, and with
// Bitterli's independent Tungsten render of the scene to about 1% outside the missing radiator
// (checked below, where Mitsuba's reference must fail the same check). The numbers are printed.
const char* exemption(const std::string& key) {
  if (key == "living-room-2")
    return "Mitsuba reference artefact at the double-layer mask blinds (ray epsilons), see the comment above";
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

TEST_P(ReferenceTest, BiasTestAgainstMitsuba) {
  LP_REQUIRE_SHARED();
  const RefCase& c = GetParam();
  RefRow row;
  ASSERT_TRUE(findRow(c.key, row)) << c.key << " is not in refs.tsv";
  const lptest::Reference ref = lptest::loadReference(row.reference);
  lptest::RenderRequest r;
  r.scene = lptest::sharedDir() + "/scenes/" + row.bench;
  r.integrator = c.integrator;
  r.spp = c.spp;
  r.seed = 1;
  const lp::RenderResult a = lptest::renderScene(r);
  r.seed = 2;
  const lp::RenderResult b = lptest::renderScene(r);
  lp::BiasTestResult result = lptest::biasTest(a.image, b.image, ref);
  if (const auto masks = blankedRegions(c.key); !masks.empty()) {
    std::cout << c << " over the whole image: " << result.report << "\n";
    const lptest::Reference maskedRef{blanked(ref.full, masks), blanked(ref.halfA, masks), blanked(ref.halfB, masks)};
    result = lptest::biasTest(blanked(a.image, masks), blanked(b.image, masks), maskedRef);
    std::cout << c << " without the reference's known defect and the unsampled highlight (" << masks.size()
              << " rectangle(s) blanked):\n";
  }
  std::cout << c << " at " << c.spp << " spp (" << a.seconds << " s + " << b.seconds << " s, invalid samples "
            << a.counters.invalidSamples + b.counters.invalidSamples << "): " << result.report << "\n";
  EXPECT_EQ(result.nonFiniteValues, 0u);
  if (!row.strict) {
    std::cout << c << ": exempt from the 1.3 bound (refs.tsv): ratio " << result.ratio << ", mean ratios "
              << result.meanRatio[0] << " " << result.meanRatio[1] << " " << result.meanRatio[2] << "\n";
    return;
  }
  if (TungstenCheck check; tungstenCheckFor(c.key, check)) {
    const lp::Image tungsten = lp::readImage(lptest::sharedDir() + "/scenes/" + c.key + "/TungstenRender.exr");
    const TungstenResult ours = compareWithTungsten(lp::scaledAverage(a.image, b.image), tungsten, check);
    const TungstenResult mitsuba = compareWithTungsten(ref.full, tungsten, check);
    std::cout << c << " against Tungsten (40x30 blocks, the missing shape left out): ours total " << ours.total
              << ", worst block " << ours.worstBlock << "; Mitsuba's reference total " << mitsuba.total
              << ", worst block " << mitsuba.worstBlock << "\n";
    EXPECT_TRUE(ours.pass) << "lightpath must agree with Tungsten where the reference is exempt";
    EXPECT_FALSE(mitsuba.pass) << "the exemption rests on Mitsuba's reference disagreeing with Tungsten";
  }
  if (const char* why = exemption(c.key); why && !HasFailure()) {
    std::cout << c << ": ratio " << result.ratio << ", mean ratios " << result.meanRatio[0] << " "
              << result.meanRatio[1] << " " << result.meanRatio[2] << (result.pass ? " (passes)" : " (fails)") << "\n";
    GTEST_SKIP() << why << "; measured ratio " << result.ratio;
  }
  EXPECT_TRUE(result.pass) << result.report;
  if (c.key == "cornell-box") {
    // The test has teeth: a 2% scale must fail it.
    const lp::BiasTestResult scaled = lptest::biasTest(a.image, b.image, ref, 1.02);
    std::cout << c << " scaled by 1.02: ratio " << scaled.ratio << "\n";
    EXPECT_FALSE(scaled.pass);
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
      {"veach-mis", 256},    // at 64 spp the variance estimate is unstable (bdpt: ratio 1.72, means within 0.3%)
      {"veach-bidir", 256},  // bdpt at 64 spp passes too (1.12, 1.08), with less margin
      {"veach-ajar", 64},
      {"living-room-2", 64},
      {"dining-room-arealight", 64},
      {"dining-room", 64},
  };
  return scenes;
}
// Where one integrator needs more samples than the scene's spp (for the reason at the top of the file).
uint32_t sppFor(const std::string& integrator, const BenchScene& scene) {
  if (integrator == "path" && scene.key == "veach-ajar") return 256;
  return scene.spp;
}

std::vector<RefCase> cases() {
  std::vector<RefCase> out;
  for (const lptest::IntegratorUnderTest& integrator : lptest::integratorsUnderTest())
    for (const BenchScene& scene : integrator.againstReferences ? benchScenes() : std::vector<BenchScene>{})
      out.push_back({integrator.name, scene.key, sppFor(integrator.name, scene)});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Shared, ReferenceTest, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<RefCase>& info) {
                           std::string name = info.param.integrator + "_" + info.param.key;
                           for (char& ch : name)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
