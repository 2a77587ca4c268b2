// Film accumulation: the box filter gives every sample exactly one pixel; tent weights are
// normalised; splats keep their energy.
#include "core/film/film.h"
#include "core/plugin/plugin.h"
#include <gtest/gtest.h>

namespace {

std::shared_ptr<lp::Film> makeFilm(const std::string& filter, int w, int h) {
  lp::Properties fp(filter);
  auto rf = lp::PluginRegistry::instance().create(lp::ObjectKind::RFilter, filter, fp);
  lp::Properties p("hdrfilm");
  p.setInt("width", w);
  p.setInt("height", h);
  p.addChild(rf);
  return std::dynamic_pointer_cast<lp::Film>(lp::PluginRegistry::instance().create(lp::ObjectKind::Film, "hdrfilm", p));
}

TEST(Film, BoxFilterPutsEachSampleInItsPixel) {
  auto film = makeFilm("box", 4, 4);
  lp::ImageBlock block({0, 0}, {4, 4}, &film->filter());
  block.put({1.0f, 2.5f}, lp::Spectrum(3.f));   // exactly on the left edge of pixel 1
  block.put({1.999f, 2.5f}, lp::Spectrum(5.f));  // right edge, still pixel 1
  film->merge(block);
  const lp::Image img = film->develop(0.0);
  EXPECT_FLOAT_EQ(img.at(1, 2, 0), 4.f);
  EXPECT_FLOAT_EQ(img.at(0, 2, 0), 0.f);
  EXPECT_FLOAT_EQ(img.at(2, 2, 0), 0.f);
}

TEST(Film, TentFilterWeightsNeighbours) {
  auto film = makeFilm("tent", 5, 5);
  lp::ImageBlock block({0, 0}, {5, 5}, &film->filter());
  block.put({2.5f, 2.5f}, lp::Spectrum(1.f));
  block.put({3.0f, 2.5f}, lp::Spectrum(3.f));
  film->merge(block);
  const lp::Image img = film->develop(0.0);
  // Pixel 2 gets weights 1 (value 1) and 0.5 (value 3): (1 + 1.5) / 1.5.
  EXPECT_NEAR(img.at(2, 2, 0), 2.5f / 1.5f, 1e-6f);
  // Pixel 3 gets weight 0.5 from value 3 only (the first sample is at distance 1 = radius).
  EXPECT_NEAR(img.at(3, 2, 0), 3.f, 1e-6f);
}

TEST(Film, SplatsKeepTheirEnergyUnderAnyFilter) {
  for (const char* f : {"box", "tent", "gaussian"}) {
    auto film = makeFilm(f, 8, 8);
    film->addSplats({{{3.3f, 4.6f}, lp::Spectrum(2.f)}, {{5.5f, 1.5f}, lp::Spectrum(1.f)}});
    const lp::Image img = film->develop(0.5);
    double sum = 0;
    for (size_t i = 0; i < img.pixels.size(); i += 3) sum += img.pixels[i];
    EXPECT_NEAR(sum, 1.5, 1e-6) << f;
  }
}

// The widest filter (radius 8: 17 pixels an axis) keeps a splat's energy, in the film and at
// its edge; a splat far outside any film (where a float's step exceeds a pixel, so that its
// footprint could round wider than the filter's) changes nothing and writes nowhere else
// (the sanitizer build would report a write past the filter tables).
TEST(Film, WidestFilterKeepsEnergyAndFarSplatsAreHarmless) {
  lp::Properties fp("gaussian");
  fp.setFloat("stddev", 2.f);
  auto rf = lp::PluginRegistry::instance().create(lp::ObjectKind::RFilter, "gaussian", fp);
  lp::Properties p("hdrfilm");
  p.setInt("width", 40);
  p.setInt("height", 40);
  p.addChild(rf);
  auto film = std::dynamic_pointer_cast<lp::Film>(lp::PluginRegistry::instance().create(lp::ObjectKind::Film, "hdrfilm", p));
  // At 2^27 a float's step is 16 pixels: raster - 8 and raster + 8 are ties that round to even,
  // for some of these splats outwards on both sides (a footprint of 33 pixels).
  lp::SplatList far;
  for (int k = 0; k < 100; ++k) {
    far.push_back({{134217728.f + 16.f * float(k), 20.3f}, lp::Spectrum(1.f)});
    far.push_back({{20.3f, 134217728.f + 16.f * float(k)}, lp::Spectrum(1.f)});
  }
  film->addSplats(far);
  film->addSplats({{{20.3f, 19.7f}, lp::Spectrum(2.f)}});
  const lp::Image img = film->develop(1.0);
  double sum = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 3) sum += img.pixels[i];
  EXPECT_NEAR(sum, 2.0, 1e-5);
  lp::ImageBlock block({0, 0}, {40, 40}, &film->filter());
  block.put({134217728.f, 20.f}, lp::Spectrum(1.f));  // outside the block: no weight anywhere
  for (const auto& v : block.data()) EXPECT_EQ(v.w, 0.0);
}

TEST(Film, CropWindowOutsideTheFilmIsAnError) {
  lp::Properties p("hdrfilm");
  p.setInt("width", 8);
  p.setInt("height", 8);
  p.setInt("cropOffsetX", 6);
  p.setInt("cropWidth", 4);
  EXPECT_THROW(lp::PluginRegistry::instance().create(lp::ObjectKind::Film, "hdrfilm", p), lp::LoadError);
}

}  // namespace
