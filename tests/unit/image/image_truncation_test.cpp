// Truncated, missing and unreadable files are LoadErrors naming the file, never half images.
#include "common/paths.h"
#include "core/error.h"
#include "core/image/image.h"
#include "test_images.h"
#include <gtest/gtest.h>
#include <stb_image_write.h>

using imagetest::ScratchDir;

namespace {

void expectLoadErrorNaming(const std::string& path, const std::string& why) {
  try {
    const lp::Image image = lp::readImage(path);
    ADD_FAILURE() << why << ": read a " << image.width << "x" << image.height << " image from " << path;
  } catch (const lp::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << why << ": " << e.what();
  }
}

// Cuts copies of `path` at several lengths and expects each to be refused.
void expectTruncationsRefused(const ScratchDir& dir, const std::string& path, const std::string& extension) {
  const std::vector<uint8_t> bytes = imagetest::fileBytes(path);
  ASSERT_GT(bytes.size(), 64u);
  for (size_t keep : {size_t(0), size_t(10), bytes.size() / 3, bytes.size() / 2, bytes.size() - 20, bytes.size() - 2,
                      bytes.size() - 1}) {
    const std::string cut = dir.file("cut-" + std::to_string(keep) + "." + extension);
    imagetest::writeBytes(cut, bytes, keep);
    expectLoadErrorNaming(cut, "truncated to " + std::to_string(keep) + " of " + std::to_string(bytes.size()) + " bytes");
  }
}

}  // namespace

TEST(TruncatedFiles, ExrIsALoadError) {
  ScratchDir dir;
  lp::writeEXR(dir.file("full.exr"), imagetest::noisyRender(imagetest::truthImage(64, 48), 0.3, 5));
  ASSERT_EQ(lp::readImage(dir.file("full.exr")).width, 64);
  expectTruncationsRefused(dir, dir.file("full.exr"), "exr");
}

TEST(TruncatedFiles, PngIsALoadError) {
  ScratchDir dir;
  lp::writePNG(dir.file("full.png"), imagetest::noisyRender(imagetest::truthImage(64, 48), 0.3, 6));
  ASSERT_EQ(lp::readImage(dir.file("full.png")).width, 64);
  expectTruncationsRefused(dir, dir.file("full.png"), "png");
}

TEST(TruncatedFiles, JpegIsALoadError) {
  ScratchDir dir;
  const int width = 64, height = 48;
  std::vector<uint8_t> rgb(width * height * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = uint8_t((i * 37) % 251);
  ASSERT_TRUE(stbi_write_jpg(dir.file("full.jpg").c_str(), width, height, 3, rgb.data(), 90));
  ASSERT_EQ(lp::readImage(dir.file("full.jpg")).width, width);
  expectTruncationsRefused(dir, dir.file("full.jpg"), "jpg");
}

TEST(TruncatedFiles, TrailingBytesAfterTheEndMarkerAreAccepted) {
  // Some cameras append data after a JPEG's end marker; only a missing end is an error.
  ScratchDir dir;
  std::vector<uint8_t> grey(16 * 16, 90);
  ASSERT_TRUE(stbi_write_jpg(dir.file("a.jpg").c_str(), 16, 16, 1, grey.data(), 90));
  std::vector<uint8_t> bytes = imagetest::fileBytes(dir.file("a.jpg"));
  bytes.insert(bytes.end(), {'e', 'x', 't', 'r', 'a'});
  imagetest::writeBytes(dir.file("b.jpg"), bytes, bytes.size());
  EXPECT_EQ(lp::readImage(dir.file("b.jpg")).width, 16);
}

TEST(CorruptFiles, JpegHuffmanTableWithMoreThan256CodesIsALoadError) {
  // stb_image trusts the counts of a define-Huffman-table segment; 272 codes made it write past
  // its 257-entry array (found by the bitmap fuzz target). The segment here is well formed
  // otherwise: its length matches the 17 + 272 bytes of its one table.
  ScratchDir dir;
  std::vector<uint8_t> grey(16 * 16, 90);
  ASSERT_TRUE(stbi_write_jpg(dir.file("a.jpg").c_str(), 16, 16, 1, grey.data(), 90));
  std::vector<uint8_t> bytes = imagetest::fileBytes(dir.file("a.jpg"));
  std::vector<uint8_t> table = {0xFF, 0xC4, 0x01, 0x23, 0x00};  // length 2 + 17 + 272 = 291
  for (int length = 1; length <= 16; ++length) table.push_back(length > 8 ? 34 : 0);
  table.insert(table.end(), 272, 0x01);
  bytes.insert(bytes.begin() + 2, table.begin(), table.end());
  imagetest::writeBytes(dir.file("b.jpg"), bytes, bytes.size());
  try {
    (void)lp::readImage(dir.file("b.jpg"));
    ADD_FAILURE() << "read a JPEG whose Huffman table has 272 codes";
  } catch (const lp::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("declares 272 codes (at most 256)"), std::string::npos) << e.what();
  }
}

// An EXR whose offset table points far past the file made the reader's position + count wrap
// around 2^64 (found by the bitmap fuzz target, kept as its seed); it must be refused.
TEST(CorruptFiles, ExrOffsetPastTheEndIsALoadError) {
  expectLoadErrorNaming(lptest::sourceDir() + "/tests/fuzz/seeds/bitmap/offset-past-the-end.exr",
                        "an offset table past the end");
}

// An EXR header that claims 16 GB of samples is refused before anything is allocated (found by
// the bitmap fuzz target, kept as its seed).
TEST(CorruptFiles, ExrClaimingGigabytesIsALoadError) {
  expectLoadErrorNaming(lptest::sourceDir() + "/tests/fuzz/seeds/bitmap/huge-data-window.exr",
                        "a data window of gigabytes");
}

TEST(MissingFiles, AreLoadErrorsNamingThePath) {
  ScratchDir dir;
  for (const std::string name : {"absent.exr", "absent.png", "absent.jpg", "absent.hdr"})
    expectLoadErrorNaming(dir.file(name), "missing file");
  std::filesystem::create_directories(dir.file("folder.exr"));
  expectLoadErrorNaming(dir.file("folder.exr"), "a folder");
  imagetest::writeBytes(dir.file("text.exr"), {'h', 'e', 'l', 'l', 'o'}, 5);
  expectLoadErrorNaming(dir.file("text.exr"), "not an EXR");
  imagetest::writeBytes(dir.file("text.hdr"), {'h', 'e', 'l', 'l', 'o'}, 5);
  expectLoadErrorNaming(dir.file("text.hdr"), "not an HDR");
  lp::writeEXR(dir.file("real.exr"), lp::Image(2, 2));
  std::filesystem::copy_file(dir.file("real.exr"), dir.file("real.tiff"));
  expectLoadErrorNaming(dir.file("real.tiff"), "unsupported extension");
}
