// Atomic writes: a failed write never damages the existing file and leaves no temporary file.
#include "core/error.h"
#include "core/image/image.h"
#include "test_images.h"
#include <gtest/gtest.h>
#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <filesystem>
#include <thread>

using imagetest::ScratchDir;

namespace {

lp::Image randomImage(int width, int height, uint64_t seed) {
  // Noise does not compress, so the file is as large as its pixels.
  return imagetest::noisyRender(imagetest::truthImage(width, height), 0.5, seed);
}

// Lowers the file-size limit so that writes beyond `bytes` fail with EFBIG (SIGXFSZ ignored),
// which makes a write fail half-way through like a full disk does.
struct FileSizeLimit {
  rlimit saved{};
  void (*savedHandler)(int) = nullptr;
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved);
    savedHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = saved;
    limited.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limited);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, savedHandler);
  }
};

}  // namespace

TEST(AtomicWrite, FailedWriteHalfWayLeavesTheOldFileIntact) {
  ScratchDir dir;
  const std::string target = dir.file("render.exr");
  lp::writeEXR(target, randomImage(8, 8, 1));
  const std::vector<uint8_t> good = imagetest::fileBytes(target);
  ASSERT_GT(good.size(), 100u);
  for (const std::string name : {"render.exr", "render.png"}) {
    const std::string path = dir.file(name);
    if (name != "render.exr") lp::writePNG(path, randomImage(8, 8, 2));
    const std::vector<uint8_t> before = imagetest::fileBytes(path);
    {
      FileSizeLimit limit(4096);  // the new 128x128 image needs far more
      EXPECT_THROW(lp::writeImage(path, randomImage(128, 128, 3)), lp::LoadError) << name;
    }
    EXPECT_EQ(imagetest::fileBytes(path), before) << name;
  }
  EXPECT_EQ(imagetest::fileBytes(target), good);
  std::vector<std::string> entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"render.exr", "render.png"}));  // no .tmp-<pid> left
  EXPECT_EQ(lp::readImage(target).pixels, randomImage(8, 8, 1).pixels);
}

TEST(AtomicWrite, ADeviceOrFifoIsWrittenIntoNotReplaced) {
  // Renaming the finished file onto an existing FIFO or device (-o /dev/null) would replace it
  // with a regular file: a FIFO read by another process here, which must get the whole EXR and
  // still be a FIFO afterwards.
  ScratchDir dir;
  const std::string fifo = dir.file("pipe.exr");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::vector<uint8_t> received;
  std::thread reader([&] { received = imagetest::fileBytes(fifo); });
  lp::writeEXR(fifo, imagetest::truthImage(8, 4));
  if (!std::filesystem::is_fifo(fifo)) {
    reader.detach();  // blocked for good in open(): nobody will write to the replaced FIFO
    FAIL() << "the FIFO was replaced by a file";
  }
  reader.join();
  ASSERT_GT(received.size(), 4u);
  EXPECT_EQ(received[0], 0x76);  // the OpenEXR magic number 20000630 (0x762f3101, little endian)
  EXPECT_EQ(received[1], 0x2f);
  EXPECT_EQ(received[2], 0x31);
  EXPECT_EQ(received[3], 0x01);
}

TEST(AtomicWrite, UnwritableFolderIsALoadErrorNamingThePath) {
  // /proc refuses new files even to root, unlike a chmod-ed folder.
  for (const std::string path : {"/proc/lightpath-test.exr", "/nonexistent-folder/x/out.png"}) {
    try {
      lp::writeImage(path, lp::Image(2, 2));
      ADD_FAILURE() << "no error for " << path;
    } catch (const lp::LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(AtomicWrite, TargetThatIsAFolderIsALoadErrorAndLeavesNoTemporary) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.file("busy.exr/inside"));
  EXPECT_THROW(lp::writeEXR(dir.file("busy.exr"), lp::Image(2, 2)), lp::LoadError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"busy.exr"});
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("busy.exr/inside")));
}

TEST(AtomicWrite, UnknownExtensionOrBadImageIsALoadError) {
  ScratchDir dir;
  EXPECT_THROW(lp::writeImage(dir.file("out.tiff"), lp::Image(2, 2)), lp::LoadError);
  EXPECT_THROW(lp::writeEXR(dir.file("out.exr"), lp::Image(2, 2, 5)), lp::LoadError);
  EXPECT_THROW(lp::writePNG(dir.file("out.png"), lp::Image()), lp::LoadError);
  lp::Image broken(4, 4);
  broken.pixels.resize(3);
  EXPECT_THROW(lp::writeEXR(dir.file("out.exr"), broken), lp::LoadError);
  EXPECT_TRUE(dir.entries().empty());
}
