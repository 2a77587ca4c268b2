// bdpt as a whole: the analytic furnace with each of bdpt's own options and through a crop
// window, the per-strategy debug images adding up to the image, the inner-path mode, and
// determinism across thread counts. (The furnace with the default options, for every albedo and
// maxDepth case: tests/regression/furnace. Agreement with `path` on the project's Cornell box:
// path_agreement_test.cpp, label slow.)
#include "common/paths.h"
#include "common/pixel_stats.h"
#include "common/scratch.h"
#include "render_helpers.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tbb/global_control.h>

using namespace lp;

namespace {

std::string furnace() { return lptest::sourceDir() + "/scenes/furnace/scene.xml"; }

std::shared_ptr<Scene> load(const std::string& path, const Defines& d, const std::string& params) {
  return bdpttest::loadScene(path, d, params);
}

// Sum of the images named s<s>-t<t>-weighted (only s >= 2 and t >= 2 with innerOnly).
Image sumStrategies(const std::vector<std::pair<std::string, Image>>& images, bool innerOnly) {
  Image sum;
  for (const auto& [name, img] : images) {
    if (name.find("-weighted") == std::string::npos) continue;
    int s = 0, t = 0;
    if (std::sscanf(name.c_str(), "s%d-t%d", &s, &t) != 2) {
      ADD_FAILURE() << "unexpected image name " << name;
      continue;
    }
    if (innerOnly && (s < 2 || t < 2)) continue;
    if (sum.pixels.empty()) sum = Image(img.width, img.height, 3);
    for (size_t i = 0; i < img.pixels.size(); ++i) sum.pixels[i] += img.pixels[i];
  }
  return sum;
}

}  // namespace

// A closed box whose walls emit Le = 1 and reflect albedo 0.5: every pixel is Le / (1 - albedo) = 2,
// whichever of bdpt's options is set (the default options are a case of the furnace table).
TEST(BdptIntegrator, FurnaceGivesItsExactValueWithEveryOption) {
  const std::vector<std::string> variants = {
      R"(<string name="misHeuristic" value="power"/>)",
      R"(<boolean name="sampleDirect" value="false"/>)",
      R"(<boolean name="lightImage" value="false"/>)",
      R"(<integer name="rrDepth" value="1"/>)",
  };
  for (const std::string& params : variants) {
    auto scene = load(furnace(), {{"integrator", "bdpt"}, {"width", "24"}, {"height", "24"}}, params);
    ASSERT_TRUE(scene);
    const Image img = bdpttest::render(*scene, 128, 1);
    const auto [mean, err] = lptest::pixelMeanAndError(img, 1);
    // Five standard errors: a 1-in-a-million miss for an unbiased estimator.
    EXPECT_NEAR(mean, 2.0, 5.0 * err) << "bdpt " << params << ": mean " << mean << " +- " << err;
    EXPECT_LT(5.0 * err, 0.02) << params;  // the tolerance stays under 1%, so a 2% bias cannot pass
  }
}

// With a crop window only the crop's pixels trace light subpaths, so the light image is scaled by
// film area / crop area (bdpt.cpp); the furnace must still give 2 in the crop, and light tracing
// alone (the unweighted t = 1 images) must still see the emission seen directly (Le = 1, s = 1)
// and after one bounce (albedo Le = 0.5, s = 2). Without the scale these would be 8.5x too small.
// The crop goes through the scene file (cropOffsetX ...), so the test covers the parse too.
TEST(BdptIntegrator, FurnaceWithCropWindowGivesItsExactValue) {
  lptest::ScratchDir dir("bdpt-crop");
  std::ifstream in(furnace());
  std::stringstream xml;
  xml << in.rdbuf();
  std::string text = xml.str();
  const std::string anchor = R"(<integer name="height" value="$height"/>)";
  const size_t at = text.find(anchor);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + anchor.size(), R"(<integer name="cropOffsetX" value="9"/><integer name="cropOffsetY" value="4"/>)"
                                  R"(<integer name="cropWidth" value="12"/><integer name="cropHeight" value="10"/>)");
  const std::string path = (dir.path / "furnace-crop.xml").string();
  std::ofstream(path) << text;
  auto scene = load(path, {{"integrator", "bdpt"}}, R"(<boolean name="strategies" value="true"/>)");
  ASSERT_TRUE(scene);
  const uint32_t spp = 2048;
  const Image img = bdpttest::render(*scene, spp, 2);
  ASSERT_EQ(img.width, 12);
  ASSERT_EQ(img.height, 10);
  const auto [mean, err] = lptest::pixelMeanAndError(img, 1);
  EXPECT_NEAR(mean, 2.0, 5.0 * err) << mean << " +- " << err;
  EXPECT_LT(5.0 * err, 0.02);
  int checked = 0;
  for (const auto& [name, strategyImage] : scene->integrator().extraImages(spp)) {
    const double expected = name == "s1-t1-unweighted" ? 1.0 : name == "s2-t1-unweighted" ? 0.5 : 0.0;
    if (expected == 0.0) continue;
    const auto [m, e] = lptest::pixelMeanAndError(strategyImage, 1);
    std::cout << name << " in the crop: " << m << " +- " << e << " (expected " << expected << ")\n";
    EXPECT_NEAR(m, expected, 5.0 * e) << name;
    EXPECT_LT(5.0 * e, 0.1 * expected) << name;  // tolerance under 10%: a 20% error cannot pass
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(BdptIntegrator, StrategyImagesAddUpToTheImage) {
  for (const bool inner : {false, true}) {
    const std::string params = std::string(R"(<boolean name="strategies" value="true"/>)") +
                               (inner ? R"(<boolean name="inner" value="true"/>)" : "");
    auto scene = load(furnace(), {{"integrator", "bdpt"}, {"width", "16"}, {"height", "12"}, {"maxDepth", "4"}}, params);
    ASSERT_TRUE(scene);
    const Image img = bdpttest::render(*scene, 8, 5);
    const auto images = scene->integrator().extraImages(8);
    ASSERT_EQ(images.size(), size_t(2 * (2 + 3 + 4 + 5) + 2))
        << "lengths 1..4 have 2, 3, 4, 5 strategies, plus the inner and boundary parts";
    const Image sum = sumStrategies(images, false);
    ASSERT_EQ(sum.pixels.size(), img.pixels.size());
    double total = 0.0;
    for (size_t i = 0; i < img.pixels.size(); ++i) {
      // Both sides are double sums rounded to float once.
      EXPECT_NEAR(sum.pixels[i], img.pixels[i], 1e-5 * std::abs(img.pixels[i]) + 1e-6) << "value " << i;
      total += img.pixels[i];
    }
    EXPECT_GT(total / double(img.pixels.size()), inner ? 0.05 : 1.0);
    if (!inner) {
      // The unweighted images estimate the same quantity per strategy: for s = 1, t = 2 (direct
      // light from the glowing walls, one bounce of albedo 0.5) that is 0.5.
      for (const auto& [name, u] : images)
        if (name == "s1-t2-unweighted") {
          double m = 0;
          for (float v : u.pixels) m += v;
          EXPECT_NEAR(m / double(u.pixels.size()), 0.5, 0.05) << name;
        }
    }
  }
}

// Each unweighted strategy image alone estimates the light of the paths it samples, which in the
// furnace (every wall emits Le and reflects diffusely with albedo a) are the paths of exactly
// k = s + t - 1 segments: Le a^(k - 1) at every pixel. The image as a whole hardly sees an error
// confined to long paths: at albedo 0.5 the paths of 6 or more segments carry a^5 = 3% of it, so
// a 2% error there moves it by 0.06%. Here every strategy of every length up to 8 is checked on
// its own. Every recorded strategy can make paths in the furnace (the pinhole camera cannot be
// hit, so t = 0 is not recorded; s = 0, t = 1 does not exist).
//
// The furnace is the sphere (scenes/furnace, shape = sphere): there cos cos / dist^2 between two
// wall points is constant, so direct light and connections have no geometric-term noise, and the
// strategies with s >= 2 and t >= 2 (and s = 1, and s = 0 below rrDepth) are exact in every
// sample. What remains is light tracing (t = 1: where on the film the splats land) and Russian
// roulette, which keeps a sensor subpath beyond rrDepth with probability about a^depth: at albedo
// 0.5 that makes the paths of 8 segments about 100 times noisier, so albedo 0.5 runs with
// rrDepth = 8 (no roulette on these lengths) and albedo 0.9 with the default rrDepth 5.
// Tolerance: five standard errors of the image mean (from the spread of the independent pixels)
// plus 1e-6 of the value for float rounding; five standard errors must stay within 2% of the
// value (so a 2% error in an exact strategy always fails, and in a noisy one at five standard
// errors or more). The camera's field of view is 90 degrees (the furnace's default 70 sees fewer light-subpath
// vertices, so light tracing is noisier for the same work).
// Measured: largest standard error 0.375% of the value at albedo 0.5 (s1-t1, light tracing),
// 0.349% at albedo 0.9 (s8-t1); all 44 strategies of each within five of them.
// Broken variant tried: StrategyRecorder::record (src/core/bidir/strategies.cpp) multiplying every
// sample of a path of 6 or more segments by 1.02. Both tests failed in all 24 strategies of
// lengths 6 to 8 (ratios 1.0200 exactly where the strategy is exact, 1.0175 to 1.0226 for
// light tracing and roulette), while the cube furnace at albedo 0.5 passed: the furnace table's
// bdpt HalfAlbedo read 2.00205 +- 0.0009 for 2, and FurnaceGivesItsExactValueWithEveryOption
// passed (the table's HighAlbedo, 0.8, did see it: 2.5155 +- 0.0017 for 2.5).
static void expectEveryUnweightedStrategyExact(double albedo, int rrDepth, uint32_t spp) {
  constexpr int MaxLength = 8;
  auto scene = load(furnace(),
                    {{"integrator", "bdpt"}, {"shape", "sphere"}, {"albedo", std::to_string(albedo)}, {"Le", "1"},
                     {"maxDepth", std::to_string(MaxLength)}, {"fov", "90"}},
                    R"(<boolean name="strategies" value="true"/><integer name="strategyMaxDepth" value=")" +
                        std::to_string(MaxLength) + R"("/><integer name="rrDepth" value=")" + std::to_string(rrDepth) +
                        R"("/>)");
  ASSERT_TRUE(scene);
  bdpttest::render(*scene, spp, 31);
  int checked = 0;
  double worstError = 0;  // the largest standard error, relative to the value
  for (const auto& [name, img] : scene->integrator().extraImages(spp)) {
    int s = 0, t = 0;
    if (name.find("-unweighted") == std::string::npos || std::sscanf(name.c_str(), "s%d-t%d", &s, &t) != 2) continue;
    ++checked;
    const double expected = std::pow(albedo, s + t - 2);
    const auto [mean, err] = lptest::pixelMeanAndError(img, 1);
    std::printf("  %-17s %.6f +- %.6f (expected %.6f, ratio %.4f)\n", name.c_str(), mean, err, expected,
                mean / expected);
    worstError = std::max(worstError, err / expected);
    EXPECT_NEAR(mean, expected, 5.0 * err + 1e-6 * expected) << name;
    EXPECT_LE(5.0 * err, 0.02 * expected) << name << ": the tolerance must stay within 2%";
  }
  EXPECT_EQ(checked, (MaxLength + 1) * (MaxLength + 2) / 2 - 1) << "lengths 1 .. 8 have 2, 3, ..., 9 strategies";
  std::printf("albedo %.1f, rrDepth %d: %d strategies, largest standard error %.3f%% of the value\n", albedo, rrDepth,
              checked, 100 * worstError);
}

TEST(BdptIntegrator, EachUnweightedStrategyGivesTheFurnaceLightOfItsPathLength) {
  expectEveryUnweightedStrategyExact(0.5, 8, 256);
}

TEST(BdptIntegrator, EachUnweightedStrategyGivesTheFurnaceLightOfItsPathLengthAtHighAlbedoWithRoulette) {
  expectEveryUnweightedStrategyExact(0.9, 5, 512);
}

// The two part images split every path length, also those longer than the strategy images
// (here maxDepth 7 against strategyMaxDepth 2): part-inner is the inner-path render of the
// same seed, and with part-boundary it adds up to the image.
TEST(BdptIntegrator, PartImagesSplitInnerFromBoundaryPaths) {
  const Defines d = {{"integrator", "bdpt"}, {"width", "16"}, {"height", "12"}, {"maxDepth", "7"}};
  auto full = load(furnace(), d, R"(<boolean name="strategies" value="true"/><integer name="strategyMaxDepth" value="2"/>)");
  auto inner = load(furnace(), d, R"(<boolean name="inner" value="true"/>)");
  ASSERT_TRUE(full && inner);
  const Image img = bdpttest::render(*full, 8, 9);
  const Image innerImg = bdpttest::render(*inner, 8, 9);
  const Image innerPart = bdpttest::extraImage(*full, 8, "part-inner");
  const Image boundaryPart = bdpttest::extraImage(*full, 8, "part-boundary");
  ASSERT_EQ(innerPart.pixels.size(), img.pixels.size());
  ASSERT_EQ(boundaryPart.pixels.size(), img.pixels.size());
  ASSERT_EQ(innerImg.pixels.size(), img.pixels.size());
  double innerTotal = 0, total = 0;
  for (size_t i = 0; i < img.pixels.size(); ++i) {
    EXPECT_NEAR(innerPart.pixels[i], innerImg.pixels[i], 1e-5 * std::abs(innerImg.pixels[i]) + 1e-6) << i;
    EXPECT_NEAR(innerPart.pixels[i] + boundaryPart.pixels[i], img.pixels[i], 1e-5 * std::abs(img.pixels[i]) + 1e-6)
        << i;
    innerTotal += innerPart.pixels[i];
    total += img.pixels[i];
  }
  // Paths of 3 to 7 segments have inner strategies: a share well above zero and below one.
  EXPECT_GT(innerTotal / total, 0.05);
  EXPECT_LT(innerTotal / total, 0.5);
}

TEST(BdptIntegrator, InnerModeKeepsExactlyTheInnerStrategies) {
  const Defines d = {{"integrator", "bdpt"}, {"width", "16"}, {"height", "12"}, {"maxDepth", "4"}};
  auto full = load(furnace(), d, R"(<boolean name="strategies" value="true"/>)");
  auto inner = load(furnace(), d, R"(<boolean name="inner" value="true"/>)");
  ASSERT_TRUE(full && inner);
  bdpttest::render(*full, 8, 9);
  const Image innerImg = bdpttest::render(*inner, 8, 9);
  const Image expected = sumStrategies(full->integrator().extraImages(8), true);
  ASSERT_EQ(expected.pixels.size(), innerImg.pixels.size());
  for (size_t i = 0; i < innerImg.pixels.size(); ++i)
    EXPECT_NEAR(innerImg.pixels[i], expected.pixels[i], 1e-5 * std::abs(expected.pixels[i]) + 1e-6) << i;
}

TEST(BdptIntegrator, SameImageForOneAndTwoThreads) {
  auto scene = load(lptest::sourceDir() + "/scenes/cornell-box/scene.xml",
                    {{"integrator", "bdpt"}, {"width", "48"}, {"height", "40"}, {"maxDepth", "6"}}, "");
  ASSERT_TRUE(scene);
  Image one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = bdpttest::render(*scene, 4, 11);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = bdpttest::render(*scene, 4, 11);
  }
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < one.pixels.size(); ++i) differing += one.pixels[i] != two.pixels[i];
  EXPECT_EQ(differing, 0u);
  double sum = 0;
  for (float v : one.pixels) sum += v;
  EXPECT_GT(sum, 0.0);
}

// sampleDirect = false takes s = 1 from the emitter walk's own choice of emitter; with an area
// light and a point light together each must still be counted once. Compared with
// sampleDirect = true (an independent estimator of the same image) on the mean. The point light's
// samplingWeight makes the walk choose it 96% of the time, so that counting the area light
// through the wrong choice (or missing it) moves the mean by many standard errors.
TEST(BdptIntegrator, SampleDirectOffCountsEveryEmitterOnce) {
  const std::string xml = R"(<scene version="0.6.0">
  <integrator type="bdpt"><integer name="maxDepth" value="4"/></integrator>
  <sensor type="perspective"><float name="fov" value="90"/>
    <transform name="toWorld"><lookat origin="0.1, 0.2, 1.3" target="0, 0.4, -1" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="24"/><rfilter type="box"/></film>
  </sensor>
  <shape type="cube"><boolean name="flipNormals" value="true"/><transform name="toWorld"><scale value="1.5"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="0.4"/><rotate x="1" angle="90"/><translate y="1.45"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 5, 5"/></emitter></shape>
  <emitter type="point"><point name="position" x="0.3" y="0.5" z="-0.2"/><rgb name="intensity" value="2, 2, 2"/>
    <float name="samplingWeight" value="8"/></emitter>
</scene>)";
  const std::string dir = lptest::binaryDir() + "/bdpt-test-scenes";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/two-lights.xml";
  std::ofstream(file) << xml;
  // Each variant renders two seeds: the image mean of their average, and its standard error
  // from the per-pixel noise MSE(A1, A2) / 2 (the image's own structure does not count).
  double mean[2], err[2];
  for (int i = 0; i < 2; ++i) {
    auto scene = load(file, {}, i == 0 ? "" : R"(<boolean name="sampleDirect" value="false"/>)");
    ASSERT_TRUE(scene);
    const Image a = bdpttest::render(*scene, 64, 21 + 2 * i), b = bdpttest::render(*scene, 64, 22 + 2 * i);
    double sum = 0.0, diff2 = 0.0;
    const size_t pixels = size_t(a.width) * a.height;
    for (size_t p = 0; p < pixels; ++p) {
      sum += 0.5 * (a.pixels[p * 3] + b.pixels[p * 3]);
      diff2 += double(a.pixels[p * 3] - b.pixels[p * 3]) * (a.pixels[p * 3] - b.pixels[p * 3]);
    }
    mean[i] = sum / double(pixels);
    const double noiseOfAverage = diff2 / double(pixels) / 2.0 / 2.0;  // per pixel, for (A1 + A2) / 2
    err[i] = std::sqrt(noiseOfAverage / double(pixels));
  }
  const double combined = std::sqrt(err[0] * err[0] + err[1] * err[1]);
  std::cout << "sampleDirect true: " << mean[0] << " +- " << err[0] << ", false: " << mean[1] << " +- " << err[1] << "\n";
  EXPECT_NEAR(mean[1], mean[0], 5.0 * combined) << mean[0] << " +- " << err[0] << " vs " << mean[1] << " +- " << err[1];
  EXPECT_LT(combined, 0.01 * mean[0]) << "the comparison must resolve a 5% error";
}

// Only a constant sky in view (the one shape sits behind the camera): every pixel is exactly
// the sky's radiance. Directly seen sky has the strategies s = 0 only (there is no s = 1, t = 1
// for an emitter at infinity), so its weight must be one.
TEST(BdptIntegrator, ConstantSkySeenDirectlyIsExact) {
  const std::string xml = R"(<scene version="0.6.0">
  <integrator type="bdpt"/>
  <sensor type="perspective"><float name="fov" value="60"/>
    <transform name="toWorld"><lookat origin="0, 0, 0" target="0, 0, -1" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sampleCount" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="12"/><rfilter type="box"/></film>
  </sensor>
  <shape type="sphere"><point name="center" x="0" y="0" z="3"/><float name="radius" value="0.5"/></shape>
  <emitter type="constant"><rgb name="radiance" value="1, 0.8, 0.6"/></emitter>
</scene>)";
  const std::string dir = lptest::binaryDir() + "/bdpt-test-scenes";
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/sky.xml";
  std::ofstream(file) << xml;
  auto scene = load(file, {}, "");
  ASSERT_TRUE(scene);
  const Image img = bdpttest::render(*scene, 4, 1);
  const float sky[3] = {1.f, 0.8f, 0.6f};
  for (size_t i = 0; i < img.pixels.size(); ++i) EXPECT_NEAR(img.pixels[i], sky[i % 3], 1e-5) << "value " << i;
}
