// The furnace for every integrator of tests/common/integrators.h: inside a closed box whose walls
// all emit Le and reflect diffusely with albedo a (scenes/furnace), every pixel converges to the
// Neumann series Le (1 + a + a^2 + ...) = Le / (1 - a), or to its first maxDepth terms when
// maxDepth is set (maxDepth counts path segments, so maxDepth 1 is the emission seen directly).
//
// The tolerance is four standard errors of the image mean, estimated from the spread of the
// (independent) pixels. The standard error must stay under 0.2% of the value, so the tolerance
// stays under 0.8% and a 2% bias cannot pass.
#include "common/integrators.h"
#include "common/pixel_stats.h"
#include "common/render.h"
#include <cmath>
#include <gtest/gtest.h>
#include <tuple>

namespace {

struct FurnaceCase {
  std::string name;
  double albedo, Le;
  int maxDepth;  // -1: unbounded

  double expected() const {
    if (maxDepth < 0) return Le / (1.0 - albedo);
    return Le * (1.0 - std::pow(albedo, maxDepth)) / (1.0 - albedo);
  }
  // Nothing but emission reaches the camera: no wall reflects, or no path is long enough to.
  bool emissionOnly() const { return albedo == 0.0 || maxDepth == 1; }
};

const std::vector<FurnaceCase>& furnaceCases() {
  static const std::vector<FurnaceCase> cases = {
      {"HalfAlbedo", 0.5, 1.0, -1},
      {"HighAlbedo", 0.8, 0.5, -1},
      {"BlackWallsGiveEmissionOnly", 0.0, 2.0, -1},
      {"MaxDepth1", 0.5, 1.0, 1},
      {"MaxDepth2", 0.5, 1.0, 2},
      {"MaxDepth3", 0.5, 1.0, 3},
  };
  return cases;
}

std::ostream& operator<<(std::ostream& os, const FurnaceCase& c) { return os << c.name; }

using FurnaceParam = std::tuple<lptest::IntegratorUnderTest, FurnaceCase>;

class Furnace : public ::testing::TestWithParam<FurnaceParam> {};

TEST_P(Furnace, ConvergesToTheNeumannSeries) {
  const auto& [integrator, c] = GetParam();
  lptest::RenderRequest r;
  r.scene = lptest::sourceDir() + "/scenes/furnace/scene.xml";
  r.integrator = integrator.name;
  r.params = integrator.params;
  r.defines = {{"albedo", std::to_string(c.albedo)}, {"Le", std::to_string(c.Le)},
               {"maxDepth", std::to_string(c.maxDepth)}};
  r.spp = 256;
  r.seed = 7;
  const lp::Image img = lptest::renderImage(r);
  const double expected = c.expected();
  // A grey scene: every estimator must keep the three channels equal.
  for (size_t i = 0; i < img.pixels.size(); i += 3) {
    ASSERT_EQ(img.pixels[i], img.pixels[i + 1]) << "value " << i;
    ASSERT_EQ(img.pixels[i], img.pixels[i + 2]) << "value " << i;
  }
  if (c.emissionOnly() && integrator.cameraSamplesOnly) {
    // Every camera ray sees exactly Le.
    for (float v : img.pixels) ASSERT_EQ(v, float(c.Le));
    return;
  }
  const lptest::MeanAndError s = lptest::pixelMeanAndError(img, 0);
  std::cout << integrator.name << " " << c.name << ": mean " << s.mean << " +- " << s.standardError << " (expected "
            << expected << ")\n";
  EXPECT_GT(s.standardError, 0.0);
  EXPECT_NEAR(s.mean, expected, 4.0 * s.standardError + 1e-6 * expected)
      << integrator.name << " albedo " << c.albedo << " maxDepth " << c.maxDepth << ": mean " << s.mean << " +- "
      << s.standardError;
  EXPECT_LT(s.standardError, 0.002 * expected) << "the tolerance must stay under 0.8%, so a 2% bias cannot pass";
}

INSTANTIATE_TEST_SUITE_P(Integrators, Furnace,
                         ::testing::Combine(::testing::ValuesIn(lptest::integratorsUnderTest()),
                                            ::testing::ValuesIn(furnaceCases())),
                         [](const ::testing::TestParamInfo<FurnaceParam>& info) {
                           return std::get<0>(info.param).testName() + "_" + std::get<1>(info.param).name;
                         });

}  // namespace
