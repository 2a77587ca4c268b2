// pcbpt as a whole. Every render here also asserts that no sample was invalid
// (lptest::renderExpectingValidSamples: the film drops NaN, Inf and negative values, so only the
// counter shows them).
#include "common/paths.h"
#include "common/pixel_stats.h"
#include "core/error.h"
#include "metrics/compare.h"
#include "common/render.h"
#include "core/render/renderer.h"
#include "render_helpers.h"
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>
#include <tbb/global_control.h>

using namespace lp;

namespace {

struct Rendered {
  Image image;
  std::string autoChoice;  // pcbpt's autoSelect: what its pilot chose (statistics "autoChoice")
};

// Renders the scene file with `integrator` (the files read it as $integrator) and `params` added
// to its integrator.
Rendered renderFile(const std::string& integrator, const std::string& path, Defines d, const std::string& params,
                    uint32_t spp, uint64_t seed, int threads = 2) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  d["integrator"] = integrator;
  auto scene = bdpttest::loadScene(path, d, params);
  scene->sensor().sampler().setSeed(seed);
  scene->sensor().sampler().setSampleCount(int(spp));
  RenderOptions ro;
  ro.progress = false;
  RenderResult r = lptest::renderExpectingValidSamples(*scene, ro, path + " " + integrator + " " + params);
  Rendered out{r.image, ""};
  for (const auto& [name, value] : scene->integrator().statistics())
    if (name == "autoChoice") out.autoChoice = value;
  return out;
}

struct Agreement {
  bool pass = false;
  double meanRatio = 0;  // of the first channel
  std::string report;
};

// Two renders a1, a2 of one integrator against two renders b1, b2 of another: the bias test's
// block ratio (4x4 blocks, <= 1.3; ../shared/references/README.md), and every channel mean
// within four standard errors. The error comes from the renders' own noise: per pixel,
// (a1 - a2)^2 / 2 estimates one render's variance, so the mean of (a1 + a2) / 2 over n pixels
// has variance mean((a1 - a2)^2) / 4n. (The bias test's fixed 1% on the means is meant for
// reference-quality images, not for these small, noisy ones.)
Agreement compare(const Image& a1, const Image& a2, const Image& b1, const Image& b2) {
  Image mean(b1.width, b1.height, b1.channels);
  for (size_t i = 0; i < mean.pixels.size(); ++i) mean.pixels[i] = 0.5f * (b1.pixels[i] + b2.pixels[i]);
  const BiasTestResult r = runBiasTest({{a1, "pcbpt 1"}, {a2, "pcbpt 2"}, {mean, "bdpt mean"}, {b1, "bdpt 1"}, {b2, "bdpt 2"}});
  Agreement out;
  out.pass = r.ratioPass;
  out.report = r.report;
  const size_t n = size_t(b1.width) * b1.height;
  for (int c = 0; c < b1.channels; ++c) {
    double a = 0, b = 0, varA = 0, varB = 0;
    for (size_t i = 0; i < n; ++i) {
      const size_t k = i * size_t(b1.channels) + size_t(c);
      a += 0.5 * (a1.pixels[k] + a2.pixels[k]);
      b += 0.5 * (b1.pixels[k] + b2.pixels[k]);
      varA += std::pow(double(a1.pixels[k]) - a2.pixels[k], 2);
      varB += std::pow(double(b1.pixels[k]) - b2.pixels[k], 2);
    }
    a /= double(n);
    b /= double(n);
    const double err = std::sqrt((varA + varB) / (4.0 * double(n) * double(n)));
    const bool ok = std::abs(a - b) <= 4.0 * err;
    out.pass = out.pass && ok;
    if (c == 0) out.meanRatio = a / b;
    out.report += "\nchannel " + std::to_string(c) + ": mean " + std::to_string(a) + " vs " + std::to_string(b) +
                  " +- " + std::to_string(err) + (ok ? " (within 4 sigma)" : " (FAIL)");
  }
  return out;
}

std::string strip() { return lptest::sourceDir() + "/scenes/occluded-strip/scene.xml"; }
std::string furnace() { return lptest::sourceDir() + "/scenes/furnace/scene.xml"; }
std::string cornell() { return lptest::sourceDir() + "/scenes/cornell-box/scene.xml"; }

}  // namespace

// scenes/occluded-strip: with about one cache path per pass, the corridor's query points mix
// records that never saw the corridor's emitter vertices. Inner paths only (s >= 2, t >= 2, the
// strategies pcbpt makes through the cache), against bdpt's inner paths.
namespace {
// On scenes/occluded-strip with `defines`: two bdpt renders (128 spp, seeds bdptSeed and +1,
// `bdptParams`) against two pcbpt renders (64 spp, seeds 1 and 2, `pcbptParams` with a sparse
// cache): with the uniform share 0.25 they agree; with none they do not, the pcbpt image's mean
// below `lostBelow` of bdpt's.
void expectOnlyTheUniformShareKeepsTheStripUnbiased(const Defines& d, const std::string& bdptParams,
                                                    const std::string& pcbptParams, uint64_t bdptSeed,
                                                    double lostBelow) {
  const std::string sparse = pcbptParams + R"(<float name="cacheRatio" value="0.0005"/><boolean name="autoSelect" value="false"/>)";
  const Image b1 = renderFile("bdpt", strip(), d, bdptParams, 128, bdptSeed).image;
  const Image b2 = renderFile("bdpt", strip(), d, bdptParams, 128, bdptSeed + 1).image;
  auto pcbpt = [&](const std::string& u, uint64_t seed) {
    return renderFile("pcbpt", strip(), d, sparse + "<float name=\"uniformShare\" value=\"" + u + "\"/>", 64, seed).image;
  };
  const Agreement withShare = compare(pcbpt("0.25", 1), pcbpt("0.25", 2), b1, b2);
  EXPECT_TRUE(withShare.pass) << withShare.report;
  // Broken variant: no uniform share.
  const Agreement without = compare(pcbpt("0", 1), pcbpt("0", 2), b1, b2);
  EXPECT_FALSE(without.pass) << without.report;
  EXPECT_LT(without.meanRatio, lostBelow) << without.report;
}
}  // namespace

// Without the share the corridor loses most of its inner-path light.
TEST(PcbptIntegrator, TheUniformShareKeepsACacheThatMissesARegionUnbiased) {
  const std::string inner = R"(<boolean name="inner" value="true"/>)";
  expectOnlyTheUniformShareKeepsTheStripUnbiased({{"width", "48"}, {"height", "48"}}, inner, inner, 11, 0.9);
}

// Cache-guided next-event estimation (cacheDirect) on the same scene, direct light only
// (maxDepth 2): with directCount 1000 the cache's draws of emitter points carry nearly all of
// s = 1's weight, and corridor A's lamp is invisible from room B, where the few records lie. With
// the uniform share the image is bdpt's; without it the corridor's direct light is lost. A wrong
// density of the cached emitter points (their beta, the K M q normalisation) or a count that
// weighed the technique where it cannot sample fails the first comparison.
TEST(PcbptIntegrator, CacheGuidedNextEventEstimationStaysUnbiasedWhereTheCacheMissesALamp) {
  expectOnlyTheUniformShareKeepsTheStripUnbiased(
      {{"width", "48"}, {"height", "48"}, {"maxDepth", "2"}}, "",
      R"(<boolean name="cacheDirect" value="true"/><float name="directCount" value="1000"/>)", 31, 0.97);
}

// Inner paths are made by the cache in pcbpt and by the pixel's own emitter subpath in bdpt;
// with the same (balance) weights over all strategies both converge to the same image.
TEST(PcbptIntegrator, InnerPathsEqualBdptsInnerPaths) {
  const Defines d{{"width", "40"}, {"height", "40"}, {"maxDepth", "6"}};
  const std::string inner = R"(<boolean name="inner" value="true"/>)";
  const Image b1 = renderFile("bdpt", cornell(), d, inner, 128, 21).image;
  const Image b2 = renderFile("bdpt", cornell(), d, inner, 128, 22).image;
  const std::string cache = inner + R"(<boolean name="autoSelect" value="false"/>)";  // the cache's inner paths
  const Image p1 = renderFile("pcbpt", cornell(), d, cache, 64, 1).image;
  const Image p2 = renderFile("pcbpt", cornell(), d, cache, 64, 2).image;
  const Agreement r = compare(p1, p2, b1, b2);
  EXPECT_TRUE(r.pass) << r.report;
  // The test can see a 3% error in the inner paths.
  Image q1 = p1, q2 = p2;
  for (float& v : q1.pixels) v *= 1.03f;
  for (float& v : q2.pixels) v *= 1.03f;
  EXPECT_FALSE(compare(q1, q2, b1, b2).pass);
}

// The furnace's exact value Le / (1 - albedo) = 2 with the thesis's settings and with the
// extremes: one cached emitter path, one connection, more neighbours than records, the
// correlation-blind counts, the record's BSDF in the distribution, the two other record
// weightings, no light image.
TEST(PcbptIntegrator, FurnaceGivesItsExactValueWithExtremeSettings) {
  const std::vector<std::string> variants = {
      "",
      R"(<integer name="emitterPaths" value="1"/><integer name="connections" value="1"/>)",
      R"(<integer name="knn" value="32"/><float name="cacheRatio" value="0.002"/>)",
      R"(<string name="misCounts" value="uncorrelated"/>)",
      R"(<string name="misCounts" value="16"/>)",
      R"(<integer name="misCounts" value="64"/><float name="cacheRatio" value="0.01"/>)",
      R"(<boolean name="autoSelect" value="false"/>)",
      R"(<boolean name="recordBsdf" value="true"/>)",
      R"(<string name="interpolation" value="distance"/>)",
      R"(<string name="interpolation" value="normal"/>)",
      R"(<boolean name="lightImage" value="false"/><boolean name="sampleDirect" value="false"/>)",
      // cache-guided next-event estimation: beside and instead of next-event estimation, with
      // and without the inner cache, under the power heuristic, without sampleDirect, and the
      // thesis's kd-tree queries
      R"(<boolean name="cacheDirect" value="true"/><float name="directCount" value="16"/>)",
      R"(<boolean name="cacheDirect" value="true"/><boolean name="plainDirect" value="false"/>)",
      R"(<boolean name="cacheDirect" value="true"/><boolean name="cacheInner" value="false"/>)"
      R"(<boolean name="plainDirect" value="false"/><integer name="connections" value="1"/>)",
      R"(<boolean name="cacheDirect" value="true"/><string name="misHeuristic" value="power"/>)",
      R"(<boolean name="cacheDirect" value="true"/><boolean name="sampleDirect" value="false"/>)",
      R"(<string name="recordLookup" value="kdtree"/>)",
      R"(<boolean name="autoSelect" value="true"/><boolean name="autoDirect" value="true"/>)",
      R"(<boolean name="autoSelect" value="true"/><boolean name="cacheDirect" value="true"/>)"
      R"(<boolean name="cacheInner" value="false"/>)",
  };
  for (const std::string& params : variants) {
    // Every variant but the default (autoSelect) and its own with the settings it names.
    const std::string all = params.empty() || params.find("autoSelect") != std::string::npos
                                ? params
                                : params + R"(<boolean name="autoSelect" value="false"/>)";
    const Image img = renderFile("pcbpt", furnace(), {{"width", "24"}, {"height", "24"}}, all, 96, 1).image;
    const lptest::MeanAndError m = lptest::pixelMeanAndError(img, 1);
    EXPECT_GT(m.standardError, 0.0);
    EXPECT_LT(m.standardError, 0.01) << params;  // a 2% error cannot hide in the noise
    EXPECT_NEAR(m.mean, 2.0, 4.0 * m.standardError) << params << ": " << m.mean << " +- " << m.standardError;
  }
}

TEST(PcbptIntegrator, TheImageDoesNotDependOnTheThreadCount) {
  const Defines d{{"width", "24"}, {"height", "20"}, {"maxDepth", "5"}};
  const Image one = renderFile("pcbpt", cornell(), d, "", 3, 9, 1).image;
  const Image two = renderFile("pcbpt", cornell(), d, "", 3, 9, 2).image;
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  EXPECT_EQ(one.pixels, two.pixels);
}

// autoSelect's pilot passes use streams of their own and are thrown away, so the image is exactly
// that of the integrator the pilot chose: bdpt's strategies alone (then bdpt's image bit for
// bit) or the cache with the chosen count (then pcbpt's image with that misCounts). Each of
// those is unbiased (the furnace, the references), so the choice cannot bias the image however
// it falls. The two scenes make the pilot choose each way (pinned: the choice is deterministic
// for a seed): the Cornell box, where the cache cannot pay for itself, and veach-ajar, where
// the light comes through the door gap; the choice is also the same for 1 and 2 threads.
namespace {
struct AutoCase {
  std::string scene;
  Defines defines;
  std::string expected;
};

void expectAutoSelectRendersWhatItChose(const AutoCase& c) {
  const std::string autoSelect = R"(<boolean name="autoSelect" value="true"/>)";
  {
    const Rendered chosen = renderFile("pcbpt", c.scene, c.defines, autoSelect, 4, 7);
    EXPECT_EQ(chosen.autoChoice, c.expected) << c.scene;
    const Rendered oneThread = renderFile("pcbpt", c.scene, c.defines, autoSelect, 4, 7, 1);
    EXPECT_EQ(oneThread.autoChoice, chosen.autoChoice) << c.scene;
    EXPECT_EQ(oneThread.image.pixels, chosen.image.pixels) << c.scene;
    const bool bdpt = chosen.autoChoice == "bdpt";
    std::string count, ratio;  // from "cache, innerCount <c>, cacheRatio <r>"
    if (!bdpt) {
      std::istringstream label(chosen.autoChoice);
      std::string word;
      while (label >> word)
        if (word == "innerCount") label >> count;
        else if (word == "cacheRatio") label >> ratio;
      if (!count.empty() && count.back() == ',') count.pop_back();
    }
    const Rendered fixed = bdpt ? renderFile("bdpt", c.scene, c.defines, "", 4, 7)
                                : renderFile("pcbpt", c.scene, c.defines,
                                             "<boolean name=\"autoSelect\" value=\"false\"/>"
                                             "<string name=\"misCounts\" value=\"" + count +
                                                 "\"/><float name=\"cacheRatio\" value=\"" + ratio + "\"/>",
                                             4, 7);
    EXPECT_EQ(chosen.image.pixels, fixed.image.pixels) << c.scene << ": " << chosen.autoChoice;
  }
}
}  // namespace

TEST(PcbptIntegrator, AutoSelectRendersExactlyWhatItChoseWhereTheCacheCannotPay) {
  expectAutoSelectRendersWhatItChose({cornell(), {{"width", "32"}, {"height", "32"}, {"maxDepth", "6"}}, "bdpt"});
}

TEST(PcbptIntegrator, AutoSelectRendersExactlyWhatItChoseWhereTheCachePays) {
  LP_REQUIRE_SHARED();
  expectAutoSelectRendersWhatItChose({lptest::sharedDir() + "/scenes/veach-ajar/bench.xml",
                                      {{"width", "64"}, {"height", "36"}},
                                      "cache, innerCount 4, cacheRatio 0.01"});
}

// Paths of at most two segments have no strategy with s >= 2 and t >= 2: pcbpt is bdpt then.
TEST(PcbptIntegrator, WithoutInnerStrategiesItIsBdpt) {
  const Defines d{{"width", "24"}, {"height", "24"}, {"maxDepth", "2"}};
  const Image p = renderFile("pcbpt", cornell(), d, "", 4, 5).image;
  const Image b = renderFile("bdpt", cornell(), d, "", 4, 5).image;
  EXPECT_EQ(p.pixels, b.pixels);
}

TEST(PcbptIntegrator, BadParametersAreErrorsAtTheirLine) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"(<integer name="emitterPaths" value="0"/>)", "emitterPaths"},
      {R"(<integer name="connections" value="0"/>)", "connections"},
      {R"(<float name="cacheRatio" value="0"/>)", "cacheRatio"},
      {R"(<float name="cacheRatio" value="1.5"/>)", "cacheRatio"},
      {R"(<integer name="knn" value="0"/>)", "knn"},
      {R"(<float name="uniformShare" value="1"/>)", "uniformShare"},
      {R"(<float name="uniformShare" value="-0.1"/>)", "uniformShare"},
      {R"(<string name="misCounts" value="sometimes"/>)", "misCounts"},
      {R"(<string name="misCounts" value="0"/>)", "misCounts"},
      {R"(<string name="misCounts" value="-4"/>)", "misCounts"},
      {R"(<string name="misCounts" value="4x"/>)", "misCounts"},
      {R"(<string name="misCounts" value="inf"/>)", "misCounts"},
      {R"(<integer name="misCounts" value="100000"/>)", "misCounts"},
      {R"(<float name="misCounts" value="0.0001"/>)", "misCounts"},
      {R"(<boolean name="autoSelect" value="false"/><string name="autoCounts" value="4,x"/>)", "autoCounts"},
      {R"(<boolean name="autoSelect" value="true"/><string name="autoCounts" value="1,,4"/>)", "autoCounts"},
      {R"(<boolean name="autoSelect" value="true"/><string name="autoCounts" value="1,nan"/>)", "autoCounts"},
      {R"(<boolean name="autoSelect" value="true"/><string name="autoCounts" value=""/>)", "autoCounts"},
      {R"(<integer name="pilotPasses" value="1"/>)", "pilotPasses"},
      {R"(<integer name="pilotStep" value="0"/>)", "pilotStep"},
      {R"(<boolean name="autoSelect" value="true"/><string name="autoCacheRatios" value="0.01,2"/>)", "autoCacheRatios"},
      {R"(<boolean name="autoSelect" value="true"/><string name="autoCounts" value="1,4,"/>)", "autoCounts"},
      {R"(<string name="interpolation" value="nearest"/>)", "interpolation"},
      {R"(<boolean name="cacheDirect" value="true"/><string name="directCount" value="0"/>)", "directCount"},
      {R"(<string name="directCount" value="many"/>)", "directCount"},
      {R"(<boolean name="plainDirect" value="false"/>)", "plainDirect"},
      {R"(<boolean name="cacheInner" value="false"/>)", "cacheInner"},
      {R"(<string name="recordLookup" value="octree"/>)", "recordLookup"},
      {R"(<float name="directCacheRatio" value="0"/>)", "directCacheRatio"},
      {R"(<float name="directCount" value="20000"/>)", "directCount"},
  };
  for (const auto& [params, name] : bad) {
    try {
      bdpttest::loadScene(furnace(), {{"integrator", "pcbpt"}}, params);
      ADD_FAILURE() << params << " was accepted";
    } catch (const LoadError& e) {
      const std::string message = e.describe();
      EXPECT_NE(message.find("scene.xml:"), std::string::npos) << message;
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
}

// With `strategies`, the part images split the image by where the samples come from: the
// cache's connections and the strategies made as bdpt makes them. With a box filter (the
// furnace's) they add up to the image, and the cache's part carries the inner paths.
TEST(PcbptIntegrator, PartImagesAddUpToTheImage) {
  auto scene = bdpttest::loadScene(furnace(), {{"integrator", "pcbpt"}, {"width", "16"}, {"height", "12"}, {"maxDepth", "4"}},
                                   R"(<boolean name="strategies" value="true"/><boolean name="autoSelect" value="false"/>)");
  ASSERT_TRUE(scene);
  const Image img = bdpttest::render(*scene, 8, 5);
  const Image cache = bdpttest::extraImage(*scene, 8, "part-cache");
  const Image bdpt = bdpttest::extraImage(*scene, 8, "part-bdpt");
  ASSERT_EQ(cache.pixels.size(), img.pixels.size());
  ASSERT_EQ(bdpt.pixels.size(), img.pixels.size());
  double cacheTotal = 0, total = 0;
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    EXPECT_NEAR(cache.pixels[i] + bdpt.pixels[i], img.pixels[i], 1e-5 * std::abs(img.pixels[i]) + 1e-6) << "value " << i;
    cacheTotal += cache.pixels[i];
    total += img.pixels[i];
  }
  // Paths of 3 and 4 segments (Le a^2 + Le a^3 = 0.375 of the 1.875 at maxDepth 4, albedo 0.5)
  // have inner strategies; their weighted share is well above zero.
  EXPECT_GT(cacheTotal / total, 0.05);
  EXPECT_LT(cacheTotal / total, 0.2);
}
