// Reconstruction filters against their definitions: the Gaussian is exp(-x^2 / (2 s^2)) shifted
// down by its value at the cut-off radius 4 s (Mitsuba 0.6's gaussian rfilter); tent and box
// take their half-width from `radius`.
#include "core/film/film.h"
#include "core/plugin/plugin.h"
#include <cmath>
#include <gtest/gtest.h>

namespace {

std::shared_ptr<lp::ReconstructionFilter> makeFilter(const std::string& type, const std::string& key = "", double value = 0) {
  lp::Properties p(type);
  if (!key.empty()) p.setFloat(key, value);
  return std::dynamic_pointer_cast<lp::ReconstructionFilter>(
      lp::PluginRegistry::instance().create(lp::ObjectKind::RFilter, type, p));
}

double gaussian(double x, double s) {
  const double r = 4.0 * s;
  return std::max(0.0, std::exp(-x * x / (2 * s * s)) - std::exp(-r * r / (2 * s * s)));
}

TEST(RFilter, GaussianWeightsFollowTheShiftedGaussian) {
  for (double s : {0.5, 0.3, 1.25}) {
    auto f = s == 0.5 ? makeFilter("gaussian") : makeFilter("gaussian", "stddev", s);
    EXPECT_FLOAT_EQ(f->radius(), float(4.0 * s)) << s;
    for (double x : {0.0, 0.1, -0.25, 0.5, 0.8, -1.0, 1.7, 3.9 * s, 4.0 * s, 4.5 * s}) {
      EXPECT_NEAR(f->eval(float(x)), gaussian(x, s), 2e-6) << "stddev " << s << " x " << x;
    }
    EXPECT_EQ(f->eval(float(4.2 * s)), 0.f);
    EXPECT_GT(f->eval(float(3.5 * s)), 0.f);
  }
  // The default stddev is 0.5: at x = 0.5 the weight is exp(-1/2) - exp(-8).
  EXPECT_NEAR(makeFilter("gaussian")->eval(0.5f), std::exp(-0.5) - std::exp(-8.0), 1e-6);
}

TEST(RFilter, TentAndBoxTakeTheirRadius) {
  auto tent = makeFilter("tent");
  EXPECT_FLOAT_EQ(tent->radius(), 1.f);
  EXPECT_NEAR(tent->eval(0.25f), 0.75f, 1e-6f);
  auto wide = makeFilter("tent", "radius", 2.5);
  EXPECT_FLOAT_EQ(wide->radius(), 2.5f);
  for (float x : {0.f, 0.5f, -1.f, 2.f, 2.4f}) EXPECT_NEAR(wide->eval(x), 1.f - std::abs(x) / 2.5f, 1e-6f) << x;
  EXPECT_EQ(wide->eval(2.6f), 0.f);

  auto box = makeFilter("box");
  EXPECT_FLOAT_EQ(box->radius(), 0.5f);
  EXPECT_EQ(box->eval(0.49f), 1.f);
  EXPECT_EQ(box->eval(0.51f), 0.f);
  auto bigBox = makeFilter("box", "radius", 1.5);
  EXPECT_FLOAT_EQ(bigBox->radius(), 1.5f);
  EXPECT_EQ(bigBox->eval(-1.45f), 1.f);
  EXPECT_EQ(bigBox->eval(1.55f), 0.f);
  EXPECT_THROW(makeFilter("tent", "radius", 0.0), lp::LoadError);
}

// Radii that would catch no sample (a black image) or splat each over tens of thousands of
// pixels are refused: the support must lie in [0.5, 8] pixels.
TEST(RFilter, RadiiOutsideHalfAPixelToEightAreRefused) {
  for (double r : {1e-30, 0.49, 8.01, 300.0, 1e6}) {
    EXPECT_THROW(makeFilter("box", "radius", r), lp::LoadError) << r;
    EXPECT_THROW(makeFilter("tent", "radius", r), lp::LoadError) << r;
  }
  EXPECT_THROW(makeFilter("gaussian", "stddev", 0.1), lp::LoadError);
  EXPECT_THROW(makeFilter("gaussian", "stddev", 2.5), lp::LoadError);
  EXPECT_NO_THROW(makeFilter("box", "radius", 0.5));
  EXPECT_NO_THROW(makeFilter("tent", "radius", 8.0));
  EXPECT_NO_THROW(makeFilter("gaussian", "stddev", 2.0));
}

TEST(RFilter, BoxOfRadiusOneAndAHalfSpreadsASampleOverThreeByThreePixels) {
  lp::Properties fp("hdrfilm");
  fp.setInt("width", 7);
  fp.setInt("height", 7);
  fp.addChild(makeFilter("box", "radius", 1.5));
  auto film = std::dynamic_pointer_cast<lp::Film>(lp::PluginRegistry::instance().create(lp::ObjectKind::Film, "hdrfilm", fp));
  lp::ImageBlock block({0, 0}, {7, 7}, &film->filter());
  block.put({3.5f, 3.5f}, lp::Spectrum(2.f));
  film->merge(block);
  const lp::Image img = film->develop(0.0);
  int lit = 0;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 7; ++x) {
      const bool inside = std::abs(x - 3) <= 1 && std::abs(y - 3) <= 1;
      EXPECT_FLOAT_EQ(img.at(x, y, 0), inside ? 2.f : 0.f) << x << "," << y;
      lit += img.at(x, y, 0) > 0.f;
    }
  EXPECT_EQ(lit, 9);
}

}  // namespace
