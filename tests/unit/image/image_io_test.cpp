// Reading and writing image files: EXR, PNG, JPEG, HDR round trips and the sRGB curve.
#include "core/error.h"
#include "core/image/exr_io.h"
#include "core/image/image.h"
#include "test_images.h"
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <algorithm>
#include <cfloat>
#include <stb_image_write.h>

using imagetest::ScratchDir;

namespace {

lp::Image awkwardValues(int width, int height, int channels) {
  // Values that half floats cannot hold: above 65504, tiny, negative, non-dyadic.
  const float specials[] = {1.f / 3.f, 1e6f, 1e-30f, -2.5f, FLT_MAX, 0.f, 65505.f, 3.14159265f};
  lp::Image image(width, height, channels);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = specials[i % 8] * (1.f + float(i) * 1e-3f);
  return image;
}

}  // namespace

TEST(ExrFiles, Float32RoundTripIsExactAndKeepsMetadata) {
  ScratchDir dir;
  const lp::Image image = awkwardValues(7, 5, 3);
  const lp::ImageMetadata metadata = {{"integrator", "bdpt"}, {"spp", "64"}, {"lightpath.seed", "7"}};
  lp::writeEXR(dir.file("out.exr"), image, metadata);
  const lp::Image back = lp::readImage(dir.file("out.exr"));
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  ASSERT_EQ(back.channels, 3);
  EXPECT_FALSE(back.displayEncoded);
  for (size_t i = 0; i < image.pixels.size(); ++i) EXPECT_EQ(back.pixels[i], image.pixels[i]) << "value " << i;

  const lp::ImageMetadata readBack = lp::readEXRMetadata(dir.file("out.exr"));
  for (const auto& pair : metadata)
    EXPECT_NE(std::find(readBack.begin(), readBack.end(), pair), readBack.end()) << pair.first;

  // float32 channels (never half) and ZIP compression, as seen by OpenEXR itself.
  Imf::InputFile file(dir.file("out.exr").c_str());
  EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
  int channelCount = 0;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it, ++channelCount)
    EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
  EXPECT_EQ(channelCount, 3);
}

TEST(ExrFiles, RgbaAndGreyRoundTrip) {
  ScratchDir dir;
  for (int channels : {1, 2, 4}) {
    const lp::Image image = awkwardValues(3, 4, channels);
    lp::writeEXR(dir.file("c.exr"), image);
    const lp::Image back = lp::readImage(dir.file("c.exr"));
    ASSERT_EQ(back.channels, channels);
    EXPECT_EQ(back.pixels, image.pixels) << channels << " channels";
  }
}

TEST(ExrFiles, ReservedMetadataKeyIsALoadError) {
  ScratchDir dir;
  EXPECT_THROW(lp::writeEXR(dir.file("bad.exr"), lp::Image(2, 2), {{"compression", "none"}}), lp::LoadError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ExrFiles, HalfRgbaAndHalfLuminanceAreRead) {
  ScratchDir dir;
  const int width = 4, height = 3;
  std::vector<Imf::Rgba> rgba(width * height);
  for (int i = 0; i < width * height; ++i) rgba[i] = Imf::Rgba(half(0.25f * i), half(1.5f), half(-0.125f * i), half(0.5f));
  {
    Imf::RgbaOutputFile file(dir.file("half.exr").c_str(), width, height, Imf::WRITE_RGBA);
    file.setFrameBuffer(rgba.data(), 1, width);
    file.writePixels(height);
  }
  const lp::Image back = lp::readImage(dir.file("half.exr"));
  ASSERT_EQ(back.channels, 4);
  for (int i = 0; i < width * height; ++i) {
    EXPECT_EQ(back.pixels[4 * i + 0], 0.25f * i);
    EXPECT_EQ(back.pixels[4 * i + 1], 1.5f);
    EXPECT_EQ(back.pixels[4 * i + 2], -0.125f * i);
    EXPECT_EQ(back.pixels[4 * i + 3], 0.5f);
  }
  {
    Imf::RgbaOutputFile file(dir.file("y.exr").c_str(), width, height, Imf::WRITE_Y);
    file.setFrameBuffer(rgba.data(), 1, width);
    file.writePixels(height);
  }
  const lp::Image grey = lp::readImage(dir.file("y.exr"));
  ASSERT_EQ(grey.channels, 1);
  EXPECT_EQ(grey.width, width);
  EXPECT_GT(grey.at(1, 0, 0), 0.f);  // luminance of (0.25, 1.5, -0.125)
}

TEST(PngFiles, RoundTripWithinOneStepOfTheSrgbEncoding) {
  ScratchDir dir;
  lp::Image image(16, 8, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = float(i) / float(image.pixels.size()) * 1.2f - 0.1f;
  for (float exposure : {1.f, 2.f}) {
    lp::writePNG(dir.file("out.png"), image, exposure);
    const lp::Image back = lp::readImage(dir.file("out.png"));
    ASSERT_EQ(back.channels, 3);
    ASSERT_EQ(back.width, 16);
    EXPECT_TRUE(back.displayEncoded);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      const float expected = lp::linearToSrgb(lp::clamp01(image.pixels[i] * exposure));
      EXPECT_NEAR(back.pixels[i], expected, 0.5f / 255.f + 1e-6f) << "value " << i << " exposure " << exposure;
    }
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

TEST(PngFiles, GreyIsOneChannel) {
  ScratchDir dir;
  lp::Image grey(5, 2, 1);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = float(i) / 9.f;
  lp::writeImage(dir.file("grey.PNG"), grey);
  const lp::Image back = lp::readImage(dir.file("grey.PNG"));
  ASSERT_EQ(back.channels, 1);
  EXPECT_NEAR(back.at(4, 1, 0), 1.f, 1e-6f);
  EXPECT_NEAR(back.at(2, 0, 0), lp::linearToSrgb(2.f / 9.f), 0.5f / 255.f + 1e-6f);
}

TEST(JpegFiles, ReadsAFileWrittenByStb) {
  ScratchDir dir;
  const int width = 32, height = 16;
  std::vector<uint8_t> rgb(width * height * 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) rgb[(y * width + x) * 3 + c] = uint8_t(40 + 4 * x + 2 * y + 30 * c);
  ASSERT_TRUE(stbi_write_jpg(dir.file("smooth.JPG").c_str(), width, height, 3, rgb.data(), 100));
  const lp::Image back = lp::readImage(dir.file("smooth.JPG"));
  ASSERT_EQ(back.width, width);
  ASSERT_EQ(back.height, height);
  ASSERT_EQ(back.channels, 3);
  EXPECT_TRUE(back.displayEncoded);
  double worst = 0;
  for (size_t i = 0; i < rgb.size(); ++i) worst = std::max(worst, std::abs(double(back.pixels[i]) - rgb[i] / 255.0));
  EXPECT_LT(worst, 4.0 / 255.0);  // quality 100 on a smooth ramp: a few code values at most
  // (stb_image_write always writes three-component JPEGs, so grey JPEGs are not tested here.)
}

TEST(HdrFiles, RadianceFileIsReadLinear) {
  ScratchDir dir;
  const float data[6] = {0.5f, 2.f, 100.f, 1e-3f, 0.25f, 7.f};
  ASSERT_TRUE(stbi_write_hdr(dir.file("two.hdr").c_str(), 2, 1, 3, data));
  const lp::Image back = lp::readImage(dir.file("two.hdr"));
  ASSERT_EQ(back.channels, 3);
  EXPECT_FALSE(back.displayEncoded);
  // RGBE keeps 8 mantissa bits relative to the pixel's largest channel.
  for (int i = 0; i < 6; ++i) {
    const float largest = i < 3 ? 100.f : 7.f;
    EXPECT_NEAR(back.pixels[i], data[i], largest / 128.f) << i;
  }
  EXPECT_NEAR(back.pixels[2], 100.f, 1.f);
}

TEST(SrgbCurve, MatchesIec61966Values) {
  EXPECT_FLOAT_EQ(lp::linearToSrgb(0.f), 0.f);
  EXPECT_FLOAT_EQ(lp::linearToSrgb(1.f), 1.f);
  EXPECT_NEAR(lp::linearToSrgb(0.5f), 0.735357f, 1e-5f);
  EXPECT_NEAR(lp::srgbToLinear(0.5f), 0.214041f, 1e-5f);
  EXPECT_FLOAT_EQ(lp::linearToSrgb(0.002f), 12.92f * 0.002f);  // linear segment
  EXPECT_FLOAT_EQ(lp::srgbToLinear(0.04f), 0.04f / 12.92f);
  for (float v = 0.f; v <= 1.f; v += 1.f / 64.f) EXPECT_NEAR(lp::srgbToLinear(lp::linearToSrgb(v)), v, 2e-6f);
  // The two pieces meet at the threshold (continuity of the curve).
  EXPECT_NEAR(lp::srgbToLinear(0.04045f), std::pow((0.04045f + 0.055f) / 1.055f, 2.4f), 1e-6f);
}

TEST(ImageType, RgbOfGreyAndColourPixels) {
  lp::Image colour(1, 1, 4);
  colour.pixels = {0.1f, 0.2f, 0.3f, 0.9f};
  EXPECT_EQ(colour.rgb(0, 0), lp::Spectrum(0.1f, 0.2f, 0.3f));
  lp::Image grey(1, 1, 1);
  grey.pixels = {0.7f};
  EXPECT_EQ(grey.rgb(0, 0), lp::Spectrum(0.7f));
}

// A buffer asked for in huge pages is an ordinary zeroed buffer of the size asked, whether the
// advice applies (several MiB), cannot (under 4 MiB, or not aligned) or meets existing contents.
TEST(ImageBuffers, ResizeZeroedGivesZerosOfTheSizeAskedWhateverTheAdvice) {
  for (const size_t n : {size_t(0), size_t(7), size_t(1) << 20, (size_t(5) << 20) + 3}) {
    std::vector<float> v(3, 2.f);
    lp::resizeZeroed(v, n);
    ASSERT_EQ(v.size(), n);
    EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](float x) { return x == 0.f; })) << n;
  }
  std::vector<uint8_t> bytes;
  lp::resizeZeroed(bytes, (size_t(9) << 20) + 1);
  EXPECT_EQ(std::count(bytes.begin(), bytes.end(), uint8_t(0)), std::ptrdiff_t(bytes.size()));
  lp::adviseHugePages(nullptr, size_t(1) << 30);  // no buffer: nothing to advise, no crash
  const lp::Image image(2000, 1500, 3);            // 36 MB of floats
  EXPECT_EQ(image.pixels.size(), size_t(2000) * 1500 * 3);
  EXPECT_EQ(image.pixels.back(), 0.f);
}
