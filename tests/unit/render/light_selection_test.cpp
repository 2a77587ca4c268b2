// Scene::sampleEmitter chooses an emitter with probability proportional to the luminance of
// its power (area lights: pi * area * radiance), and emitterPmf reports the same probability.
#include "core/math/rng.h"
#include "core/scene/scene.h"
#include "test_scenes.h"
#include <cmath>
#include <gtest/gtest.h>

namespace {

// Two area lights: radiance 2 on a 2x2 square (power 8 pi) and radiance (1, 6, 1) on a square
// of side 1 (luminance 0.212671 + 6 * 0.715160 + 0.072169 = 4.5758, power 4.5758 pi), plus a point light
// of intensity 0.5 (power 2 pi).
const char* twoLightsXml = R"(<scene version="0.6.0">
  <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film></sensor>
  <shape type="rectangle"><emitter type="area"><rgb name="radiance" value="2"/></emitter></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="0.5"/><translate z="3"/></transform>
    <emitter type="area"><rgb name="radiance" value="1, 6, 1"/></emitter></shape>
  <emitter type="point"><rgb name="intensity" value="0.5"/><point name="position" x="0" y="1" z="0"/></emitter>
</scene>
)";

TEST(LightSelection, ProportionalToLuminanceOfPower) {
  auto scene = lptest::buildFromXml(twoLightsXml);
  ASSERT_EQ(scene->emitters().size(), 3u);
  std::vector<double> expected;
  double total = 0;
  for (const auto& e : scene->emitters()) {
    // Luminance with the Rec. 709 weights.
    const lp::Spectrum p = e->power();
    expected.push_back(0.212671 * p.x + 0.715160 * p.y + 0.072169 * p.z);
    total += expected.back();
  }
  for (double& e : expected) e /= total;
  // Each emitter's power, whatever order the scene keeps them in: 8 pi, 4.5758 pi, 2 pi.
  std::vector<double> sorted = expected;
  std::sort(sorted.begin(), sorted.end());
  const double sum = 8.0 + 4.5758 + 2.0;
  EXPECT_NEAR(sorted[2], 8.0 / sum, 1e-4);
  EXPECT_NEAR(sorted[1], 4.5758 / sum, 1e-4);
  EXPECT_NEAR(sorted[0], 2.0 / sum, 1e-4);

  const int n = 100000;
  std::vector<int> counts(3, 0);
  lp::PCG32 rng(3, 4);
  for (int i = 0; i < n; ++i) {
    float pmf = 0.f;
    const lp::Emitter* e = scene->sampleEmitter(rng.nextFloat(), pmf);
    ASSERT_NE(e, nullptr);
    ++counts[e->index()];
    ASSERT_NEAR(pmf, expected[e->index()], 1e-5);
    ASSERT_EQ(pmf, scene->emitterPmf(*e));
  }
  for (int i = 0; i < 3; ++i) {
    const double p = expected[i], sigma = std::sqrt(n * p * (1 - p));
    std::printf("  emitter %d: %d draws, expected %.1f +- %.1f\n", i, counts[i], n * p, sigma);
    EXPECT_NEAR(counts[i], n * p, 4 * sigma) << "emitter " << i;
    EXPECT_NEAR(scene->emitterPmf(*scene->emitters()[i]), p, 1e-5);
  }
}

// samplingWeight multiplies an area light's power, and so its share.
TEST(LightSelection, SamplingWeightScalesTheShare) {
  std::string xml = twoLightsXml;
  const std::string first = R"(<emitter type="area"><rgb name="radiance" value="2"/>)";
  xml.replace(xml.find(first), first.size(), R"(<emitter type="area"><rgb name="radiance" value="2"/><float name="samplingWeight" value="3"/>)");
  auto scene = lptest::buildFromXml(xml);
  double big = 0;
  for (const auto& e : scene->emitters()) big = std::max(big, double(scene->emitterPmf(*e)));
  EXPECT_NEAR(big, 24.0 / (24.0 + 4.5758 + 2.0), 1e-4);
}

// A negative samplingWeight is refused at its file:line by every emitter (one reader,
// readSamplingWeight in emitter.h).
TEST(LightSelection, NegativeSamplingWeightIsAnError) {
  const std::string weight = R"(<float name="samplingWeight" value="-1"/>)";
  for (const std::string& emitter :
       {"<emitter type=\"point\">\n" + weight + "</emitter>", "<emitter type=\"spot\">\n" + weight + "</emitter>",
        "<emitter type=\"directional\">\n" + weight + "</emitter>", "<emitter type=\"constant\">\n" + weight + "</emitter>",
        "<emitter type=\"sunsky\">\n" + weight + "</emitter>",
        "<shape type=\"rectangle\"><emitter type=\"area\">\n" + weight + "</emitter></shape>"}) {
    const std::string xml = R"(<scene version="0.6.0"><sensor type="perspective"><film type="hdrfilm">)"
                            R"(<integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>)" +
                            emitter + "</scene>";
    try {
      lptest::buildFromXml(xml);
      ADD_FAILURE() << "accepted: " << emitter;
    } catch (const lp::LoadError& e) {
      EXPECT_NE(std::string(e.what()).find("samplingWeight"), std::string::npos) << e.describe();
      EXPECT_EQ(e.where().file, "test-scene.xml") << e.describe();
      EXPECT_EQ(e.where().line, 2) << "the weight's own line: " << e.describe();
    }
  }
}

}  // namespace
