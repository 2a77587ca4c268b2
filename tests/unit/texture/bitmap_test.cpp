// bitmap: texel lookups, orientation, wrap modes, gamma, uv transform, channels, errors.
#include "texture_helpers.h"
#include "core/file_cache.h"

using namespace lp;
using namespace lptest;

namespace {

// 4 x 2 float RGB image: R = x + 4 y + 1 (1..8), G = 10 R, B = 0.5. Row 0 is the file's top row.
std::string writeGridEXR() {
  const std::string path = scratchDir() + "/grid.exr";
  Image img(4, 2, 3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const float r = float(x + 4 * y + 1);
      img.at(x, y, 0) = r;
      img.at(x, y, 1) = 10.f * r;
      img.at(x, y, 2) = 0.5f;
    }
  writeEXR(path, img);
  return path;
}

Properties bitmapProps(const std::string& path) {
  Properties p("bitmap");
  p.setString("filename", path, sceneLocation());
  return p;
}

std::shared_ptr<const Texture> grid(const std::string& filter = "bilinear", const std::string& wrap = "repeat") {
  Properties p = bitmapProps(writeGridEXR());
  p.setString("filterType", filter);
  p.setString("wrapMode", wrap);
  return makeTexture("bitmap", p);
}

// Texel centres: u = (x + 0.5) / 4, v = (y + 0.5) / 2.
TEST(Bitmap, TexelCentresAndOrientation) {
  for (const char* filter : {"nearest", "bilinear", "trilinear", "ewa"}) {
    auto tex = grid(filter);
    EXPECT_FLOAT_EQ(tex->eval(at(0.125f, 0.25f)).x, 1.f) << filter;   // top-left texel of the file
    EXPECT_FLOAT_EQ(tex->eval(at(0.875f, 0.25f)).x, 4.f) << filter;   // top-right
    EXPECT_FLOAT_EQ(tex->eval(at(0.125f, 0.75f)).x, 5.f) << filter;   // second row: v grows downwards
    EXPECT_FLOAT_EQ(tex->eval(at(0.875f, 0.75f)).y, 80.f) << filter;
    EXPECT_FLOAT_EQ(tex->eval(at(0.375f, 0.25f)).z, 0.5f) << filter;
  }
}

TEST(Bitmap, NearestPicksTheContainingTexel) {
  auto tex = grid("nearest");
  EXPECT_FLOAT_EQ(tex->eval(at(0.01f, 0.01f)).x, 1.f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.26f, 0.49f)).x, 2.f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.74f, 0.51f)).x, 7.f);
}

TEST(Bitmap, BilinearInterpolatesBetweenCentres) {
  auto tex = grid("bilinear");
  EXPECT_FLOAT_EQ(tex->eval(at(0.25f, 0.25f)).x, 1.5f);          // halfway between texels 0 and 1
  EXPECT_FLOAT_EQ(tex->eval(at(0.125f, 0.5f)).x, 3.f);           // halfway between rows: (1 + 5) / 2
  // Weights (1 - 0.75, 0.75) along u and (0.75, 0.25) along v around texels 1, 2 / 5, 6.
  EXPECT_NEAR(tex->eval(at(0.3125f, 0.375f)).x, 0.75f * (0.25f * 1 + 0.75f * 2) + 0.25f * (0.25f * 5 + 0.75f * 6), 1e-5f);
}

TEST(Bitmap, WrapModes) {
  // Repeat: u = 0 lies between the last and the first column.
  EXPECT_FLOAT_EQ(grid("bilinear", "repeat")->eval(at(0.f, 0.25f)).x, 2.5f);
  EXPECT_FLOAT_EQ(grid("nearest", "repeat")->eval(at(1.125f, 0.25f)).x, 1.f);
  EXPECT_FLOAT_EQ(grid("nearest", "repeat")->eval(at(-0.125f, 0.25f)).x, 4.f);
  EXPECT_FLOAT_EQ(grid("nearest", "repeat")->eval(at(0.125f, 1.25f)).x, 1.f);
  // Mirror: the texel beyond an edge is the edge texel, then the image runs backwards.
  EXPECT_FLOAT_EQ(grid("nearest", "mirror")->eval(at(-0.125f, 0.25f)).x, 1.f);
  EXPECT_FLOAT_EQ(grid("nearest", "mirror")->eval(at(-0.375f, 0.25f)).x, 2.f);
  EXPECT_FLOAT_EQ(grid("nearest", "mirror")->eval(at(1.125f, 0.25f)).x, 4.f);
  EXPECT_FLOAT_EQ(grid("nearest", "mirror")->eval(at(2.125f, 0.25f)).x, 1.f);
  // Clamp: the edge texel extends outwards.
  EXPECT_FLOAT_EQ(grid("bilinear", "clamp")->eval(at(0.f, 0.25f)).x, 1.f);
  EXPECT_FLOAT_EQ(grid("nearest", "clamp")->eval(at(-7.f, 9.f)).x, 5.f);
  // Zero and one: outside texels read 0 or 1.
  EXPECT_FLOAT_EQ(grid("nearest", "zero")->eval(at(-0.125f, 0.25f)).x, 0.f);
  EXPECT_FLOAT_EQ(grid("bilinear", "zero")->eval(at(0.f, 0.25f)).x, 0.5f);
  EXPECT_FLOAT_EQ(grid("nearest", "one")->eval(at(0.125f, -0.2f)).y, 1.f);
  EXPECT_FLOAT_EQ(grid("bilinear", "one")->eval(at(0.f, 0.25f)).y, 5.5f);
  // "black" and "white" are Mitsuba's aliases.
  EXPECT_FLOAT_EQ(grid("nearest", "black")->eval(at(-0.125f, 0.25f)).x, 0.f);
  EXPECT_FLOAT_EQ(grid("nearest", "white")->eval(at(-0.125f, 0.25f)).x, 1.f);
}

TEST(Bitmap, SeparateWrapModesPerAxis) {
  Properties p = bitmapProps(writeGridEXR());
  p.setString("filterType", "nearest");
  p.setString("wrapModeU", "clamp");
  p.setString("wrapModeV", "zero");
  auto tex = makeTexture("bitmap", p);
  EXPECT_FLOAT_EQ(tex->eval(at(-3.f, 0.25f)).x, 1.f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.125f, -0.25f)).x, 0.f);
}

TEST(Bitmap, UvScaleAndOffset) {
  Properties p = bitmapProps(writeGridEXR());
  p.setString("filterType", "nearest");
  p.setFloat("uscale", 2.f);
  p.setFloat("vscale", 0.5f);
  p.setFloat("uoffset", 0.125f);
  p.setFloat("voffset", 0.5f);
  auto tex = makeTexture("bitmap", p);
  // uv' = (0.25 * 2 + 0.125, 0.2 * 0.5 + 0.5) = (0.625, 0.6): texel (2, 1), R = 7.
  EXPECT_FLOAT_EQ(tex->eval(at(0.25f, 0.2f)).x, 7.f);
  // uv' = (0.05 * 2 + 0.125, 0 + 0.5) -> (0.225, 0.5): texel (0, 1), R = 5.
  EXPECT_FLOAT_EQ(tex->eval(at(0.05f, 0.f)).x, 5.f);
}

TEST(Bitmap, MeanMaximumAndFloat) {
  auto tex = grid("bilinear");
  EXPECT_FLOAT_EQ(tex->mean().x, 4.5f);
  EXPECT_FLOAT_EQ(tex->mean().y, 45.f);
  EXPECT_FLOAT_EQ(tex->mean().z, 0.5f);
  EXPECT_FLOAT_EQ(tex->maximum(), 80.f);
  EXPECT_FLOAT_EQ(tex->evalFloat(at(0.125f, 0.25f)), (1.f + 10.f + 0.5f) / 3.f);
  EXPECT_FALSE(tex->isConstant());
}

TEST(Bitmap, FloatImagesAreLinearUnlessGammaIsGiven) {
  Properties p = bitmapProps(writeGridEXR());
  p.setString("filterType", "nearest");
  p.setFloat("gamma", 2.f);
  auto tex = makeTexture("bitmap", p);
  EXPECT_FLOAT_EQ(tex->eval(at(0.375f, 0.25f)).x, 4.f);  // 2^2
  EXPECT_FLOAT_EQ(tex->eval(at(0.375f, 0.25f)).z, 0.25f);
}

// An 8-bit PNG whose stored bytes are 128 (R), 64 (G), 255 (B), alpha 51.
std::string writeBytesPNG(bool alpha) {
  const std::string path = scratchDir() + (alpha ? "/bytes_rgba.png" : "/bytes_rgb.png");
  Image img(2, 2, alpha ? 4 : 3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      // writePNG sRGB-encodes linear values; these decode from exactly the bytes wanted.
      img.at(x, y, 0) = srgbToLinear(128.f / 255.f);
      img.at(x, y, 1) = srgbToLinear(64.f / 255.f);
      img.at(x, y, 2) = 1.f;
      if (alpha) img.at(x, y, 3) = 51.f / 255.f;
    }
  writePNG(path, img);
  const Image back = readImage(path);
  EXPECT_TRUE(back.displayEncoded);
  EXPECT_FLOAT_EQ(back.at(0, 0, 0), 128.f / 255.f);
  EXPECT_FLOAT_EQ(back.at(0, 0, 1), 64.f / 255.f);
  return path;
}

TEST(Bitmap, EightBitGammaHandling) {
  const std::string path = writeBytesPNG(false);
  // Automatic and -1: the sRGB curve; 128/255 -> 0.2158605, 64/255 -> 0.0512695 (by hand, IEC 61966-2-1).
  for (float gamma : {0.f, -1.f}) {
    Properties p = bitmapProps(path);
    if (gamma != 0.f) p.setFloat("gamma", gamma);
    const Spectrum s = makeTexture("bitmap", p)->eval(at(0.5f, 0.5f));
    EXPECT_NEAR(s.x, 0.2158605f, 1e-6f) << gamma;
    EXPECT_NEAR(s.y, 0.0512695f, 1e-6f) << gamma;
    EXPECT_NEAR(s.z, 1.f, 1e-6f) << gamma;
  }
  Properties linear = bitmapProps(path);
  linear.setFloat("gamma", 1.f);
  EXPECT_NEAR(makeTexture("bitmap", linear)->eval(at(0.5f, 0.5f)).x, 128.f / 255.f, 1e-6f);
  Properties power = bitmapProps(path);
  power.setFloat("gamma", 2.2f);
  EXPECT_NEAR(makeTexture("bitmap", power)->eval(at(0.5f, 0.5f)).x, 0.2195197f, 1e-6f);  // (128/255)^2.2
}

TEST(Bitmap, ChannelSelectionKeepsAlphaLinear) {
  const std::string path = writeBytesPNG(true);
  Properties a = bitmapProps(path);
  a.setString("channel", "a");
  auto alpha = makeTexture("bitmap", a);
  EXPECT_NEAR(alpha->evalFloat(at(0.5f, 0.5f)), 0.2f, 1e-6f);  // 51/255, not sRGB-decoded
  EXPECT_NEAR(alpha->eval(at(0.5f, 0.5f)).z, 0.2f, 1e-6f);     // monochrome: all three channels
  Properties r = bitmapProps(path);
  r.setString("channel", "R");
  EXPECT_NEAR(makeTexture("bitmap", r)->evalFloat(at(0.5f, 0.5f)), 0.2158605f, 1e-6f);
  // Without a channel, RGBA is used as RGB.
  EXPECT_NEAR(makeTexture("bitmap", bitmapProps(path))->eval(at(0.5f, 0.5f)).y, 0.0512695f, 1e-6f);
  Properties bad = bitmapProps(path);
  bad.setString("channel", "q", SourceLocation{"/nowhere/scene.xml", 30, 3});
  try {
    makeTexture("bitmap", bad);
    FAIL() << "an unknown channel must be a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 30);
    EXPECT_NE(std::string(e.what()).find("r, g, b, a"), std::string::npos) << e.what();
  }
}

TEST(Bitmap, MissingAndTruncatedFilesAreLoadErrorsAtTheFilename) {
  const std::string full = scratchDir() + "/full.jpg", cut = scratchDir() + "/cut.jpg";
  writeTestJPEG(full, 32, 16, size_t(-1));
  EXPECT_NO_THROW(makeTexture("bitmap", bitmapProps(full)));
  const size_t size = std::filesystem::file_size(full);
  writeTestJPEG(cut, 32, 16, size / 2);
  for (const std::string& path : {cut, scratchDir() + "/does-not-exist.png"}) {
    try {
      makeTexture("bitmap", bitmapProps(path));
      ADD_FAILURE() << path << " must not load";
    } catch (const LoadError& e) {
      EXPECT_EQ(e.where().file, "/nowhere/scene.xml") << e.describe();
      EXPECT_EQ(e.where().line, 12) << e.describe();
    }
  }
}

TEST(Bitmap, BadParametersAreLoadErrors) {
  Properties wrap = bitmapProps(writeGridEXR());
  wrap.setString("wrapMode", "spiral", SourceLocation{"/nowhere/scene.xml", 40, 1});
  EXPECT_THROW(makeTexture("bitmap", wrap), LoadError);
  Properties filter = bitmapProps(writeGridEXR());
  filter.setString("filterType", "gaussian");
  EXPECT_THROW(makeTexture("bitmap", filter), LoadError);
  Properties gamma = bitmapProps(writeGridEXR());
  gamma.setFloat("gamma", -3.f);
  EXPECT_THROW(makeTexture("bitmap", gamma), LoadError);
}

}  // namespace

// While a scene builds, bitmaps that name one file share its decode (core/file_cache.h) only
// when gamma and channel agree too. Broken variant rejected: gamma or channel left out of the
// cache key (the second texture then shows the first one's values).
TEST(Bitmap, TexturesOfOneFileShareTheDecodeOnlyWithTheSameGammaAndChannel) {
  const std::string path = writeBytesPNG(false);
  const FileCacheScope building;
  Properties srgb = bitmapProps(path);
  Properties linear = bitmapProps(path);
  linear.setFloat("gamma", 1.f);
  Properties green = bitmapProps(path);
  green.setString("channel", "g");
  const auto a = makeTexture("bitmap", srgb), b = makeTexture("bitmap", linear), c = makeTexture("bitmap", green),
             d = makeTexture("bitmap", bitmapProps(path));
  EXPECT_NEAR(a->eval(at(0.5f, 0.5f)).x, 0.2158605f, 1e-6f);  // sRGB-decoded 128/255
  EXPECT_FLOAT_EQ(b->eval(at(0.5f, 0.5f)).x, 128.f / 255.f);   // as stored
  EXPECT_NEAR(c->eval(at(0.5f, 0.5f)).x, 0.0512695f, 1e-6f);  // the green channel, grey
  EXPECT_TRUE(c->mean().x == c->mean().z);
  EXPECT_EQ(d->eval(at(0.5f, 0.5f)).x, a->eval(at(0.5f, 0.5f)).x);
}
