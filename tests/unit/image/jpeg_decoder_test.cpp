// JPEG textures are decoded by libjpeg-turbo (jpeg_io.cpp). Checked against stb_image, an
// independent decoder, on every JPEG of the shared scenes (baseline and progressive, photos
// and drawings); a true one-component file; corrupt entropy data refused instead of decoded
// into a wrong texture, a warning about the header alone not; a header claiming gigabytes
// refused before anything is allocated.
//
// Broken variants rejected: the 8-bit samples scaled by 1/256 instead of 1/255 (a texel of
// code value v is then v / 256 apart: a mean of 0.1 is passed by any file averaging above 26,
// and the k / 255 check of the grey test fails); R and B swapped (tens of code values at the
// worst texel of any coloured photo); libjpeg's warnings ignored (the corrupt file decodes);
// every warning fatal (the JFIF 2 file is refused).
#include "common/paths.h"
#include "core/error.h"
#include "core/image/image.h"
#include "test_images.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <jpeglib.h>
#include <stb_image_write.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_JPEG
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace fs = std::filesystem;
using imagetest::ScratchDir;

namespace {

// A one-component (grey) baseline JPEG written by libjpeg itself (stb_image_write always
// writes three components).
void writeGreyJpeg(const std::string& path, int width, int height, const std::vector<uint8_t>& grey) {
  FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  jpeg_compress_struct cinfo;
  jpeg_error_mgr errors;
  cinfo.err = jpeg_std_error(&errors);
  jpeg_create_compress(&cinfo);
  jpeg_stdio_dest(&cinfo, file);
  cinfo.image_width = JDIMENSION(width);
  cinfo.image_height = JDIMENSION(height);
  cinfo.input_components = 1;
  cinfo.in_color_space = JCS_GRAYSCALE;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 100, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<uint8_t*>(grey.data()) + size_t(cinfo.next_scanline) * size_t(width);
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::fclose(file);
}

}  // namespace

TEST(JpegDecoder, AgreesWithStbOnEverySharedSceneJpeg) {
  LP_REQUIRE_SHARED();
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(lptest::sharedDir() + "/scenes")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".jpg" && ext != ".jpeg" && ext != ".JPG") continue;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    const lp::Image ours = lp::readImage(path);
    int w = 0, h = 0, c = 0;
    uint8_t* stb = stbi_load(path.c_str(), &w, &h, &c, 0);
    ASSERT_NE(stb, nullptr) << stbi_failure_reason();
    ASSERT_EQ(ours.width, w);
    ASSERT_EQ(ours.height, h);
    ASSERT_EQ(ours.channels, c);
    EXPECT_TRUE(ours.displayEncoded);
    // Two IDCTs and two chroma upsamplers differ by rounding: measured on these 18 files, the
    // worst texel 0 to 3 code values apart and the mean 0.000 to 0.060 (three photos near 0.06).
    double worst = 0.0, sum = 0.0;
    const size_t n = size_t(w) * size_t(h) * size_t(c);
    for (size_t i = 0; i < n; ++i) {
      const double d = std::abs(double(ours.pixels[i]) * 255.0 - double(stb[i]));
      worst = std::max(worst, d);
      sum += d;
    }
    stbi_image_free(stb);
    EXPECT_LE(worst, 4.0);
    EXPECT_LT(sum / double(n), 0.1);
    ++files;
  }
  EXPECT_GE(files, 18);  // the 18 JPEGs of the shared scenes
}

TEST(JpegDecoder, GreyFileIsOneChannelAndKeepsItsValues) {
  ScratchDir dir;
  const int width = 24, height = 8;
  std::vector<uint8_t> grey(size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) grey[size_t(y) * width + x] = uint8_t(20 + 8 * x + y);
  writeGreyJpeg(dir.file("grey.jpg"), width, height, grey);
  const lp::Image back = lp::readImage(dir.file("grey.jpg"));
  ASSERT_EQ(back.channels, 1);
  ASSERT_EQ(back.width, width);
  ASSERT_EQ(back.height, height);
  double worst = 0.0;
  for (size_t i = 0; i < grey.size(); ++i) worst = std::max(worst, std::abs(double(back.pixels[i]) * 255.0 - grey[i]));
  EXPECT_LE(worst, 2.0);  // quality 100 on a smooth ramp
  // Exactly k / 255, as the other 8-bit readers scale (the linearisation table relies on it).
  for (float v : back.pixels) EXPECT_EQ(float(int(v * 255.f + 0.5f)) * (1.f / 255.f), v);
}

TEST(JpegDecoder, CorruptEntropyDataIsALoadError) {
  // Bytes between the end of the scan and the end-of-image marker: libjpeg warns ("extraneous
  // bytes before marker") and would decode the rest; a texture from a damaged file is refused.
  ScratchDir dir;
  std::vector<uint8_t> rgb(16 * 16 * 3, 120);
  ASSERT_TRUE(stbi_write_jpg(dir.file("a.jpg").c_str(), 16, 16, 3, rgb.data(), 90));
  std::vector<uint8_t> bytes = imagetest::fileBytes(dir.file("a.jpg"));
  ASSERT_GE(bytes.size(), 4u);
  ASSERT_EQ(bytes[bytes.size() - 2], 0xFF);
  ASSERT_EQ(bytes[bytes.size() - 1], 0xD9);
  const uint8_t junk[] = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0x01};
  bytes.insert(bytes.end() - 2, junk, junk + sizeof junk);
  imagetest::writeBytes(dir.file("b.jpg"), bytes, bytes.size());
  try {
    (void)lp::readImage(dir.file("b.jpg"));
    ADD_FAILURE() << "decoded a JPEG with extraneous bytes in its entropy data";
  } catch (const lp::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("b.jpg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Corrupt JPEG data"), std::string::npos) << e.what();
  }
}

TEST(JpegDecoder, AHeaderClaimingGigabytesIsRefusedBeforeAllocating) {
  // A 16 x 16 file whose frame header claims 65500 x 65500 (12.9 GB of samples): refused at
  // the header with the size, as stb_image refused it, not a 51 GB float image attempted.
  ScratchDir dir;
  std::vector<uint8_t> rgb(16 * 16 * 3, 90);
  ASSERT_TRUE(stbi_write_jpg(dir.file("a.jpg").c_str(), 16, 16, 3, rgb.data(), 90));
  std::vector<uint8_t> bytes = imagetest::fileBytes(dir.file("a.jpg"));
  size_t sof = 0;
  for (size_t i = 2; i + 9 < bytes.size(); ++i)
    if (bytes[i] == 0xFF && (bytes[i + 1] == 0xC0 || bytes[i + 1] == 0xC2)) {
      sof = i;
      break;
    }
  ASSERT_GT(sof, 0u);
  for (size_t k : {sof + 5, sof + 7}) {  // height, then width, big-endian
    bytes[k] = 0xFF;
    bytes[k + 1] = 0xDC;
  }
  imagetest::writeBytes(dir.file("huge.jpg"), bytes, bytes.size());
  try {
    (void)lp::readImage(dir.file("huge.jpg"));
    ADD_FAILURE() << "decoded a JPEG that claims 65500 x 65500";
  } catch (const lp::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("too large (65500 x 65500 x 3)"), std::string::npos) << e.what();
  }
}

TEST(JpegDecoder, AWarningAboutTheHeaderAloneStillDecodes) {
  // JFIF version 2.1, which libjpeg does not know ("Warning: unknown JFIF revision number"):
  // the pixels are as the file means them, so the file is read (as stb_image read it).
  ScratchDir dir;
  std::vector<uint8_t> rgb(16 * 16 * 3, 90);
  ASSERT_TRUE(stbi_write_jpg(dir.file("a.jpg").c_str(), 16, 16, 3, rgb.data(), 90));
  std::vector<uint8_t> bytes = imagetest::fileBytes(dir.file("a.jpg"));
  const uint8_t jfif[] = {'J', 'F', 'I', 'F', 0};
  auto at = std::search(bytes.begin(), bytes.end(), jfif, jfif + 5);
  ASSERT_NE(at, bytes.end()) << "stb_image_write wrote no JFIF segment";
  at[5] = 2;  // the major version
  imagetest::writeBytes(dir.file("v2.jpg"), bytes, bytes.size());
  const lp::Image image = lp::readImage(dir.file("v2.jpg"));
  EXPECT_EQ(image.width, 16);
  EXPECT_NEAR(image.pixels[0], 90.f / 255.f, 3.f / 255.f);
}
