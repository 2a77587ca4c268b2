// OpenEXR reading (RGB, RGBA, Y, half or float) and float32 ZIP writing through memory streams,
// so that the file on disk is written in one atomic step (image_io_internal.h).
#include "core/image/exr_io.h"
#include "core/error.h"
#include "core/image/image_io_internal.h"
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/Iex.h>
#include <cstring>

namespace lp {

namespace {

// Reads from bytes already in memory; running past the end is an exception, which is how
// OpenEXR learns that a file is truncated.
class MemoryInputStream : public Imf::IStream {
 public:
  MemoryInputStream(const std::string& path, const std::vector<uint8_t>& bytes)
      : Imf::IStream(path.c_str()), bytes_(bytes) {}
  bool read(char destination[], int count) override {
    // Compared without adding to position_: a corrupt offset table can seek to any 64-bit
    // position, where position_ + count would wrap around (found by the bitmap fuzzer).
    if (count < 0 || position_ > bytes_.size() || uint64_t(count) > bytes_.size() - position_)
      throw Iex::InputExc("the file ends early (truncated)");
    std::memcpy(destination, bytes_.data() + position_, size_t(count));
    position_ += uint64_t(count);
    return position_ < bytes_.size();
  }
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t position) override { position_ = position; }

 private:
  const std::vector<uint8_t>& bytes_;
  uint64_t position_ = 0;
};

class MemoryOutputStream : public Imf::OStream {
 public:
  MemoryOutputStream(const std::string& path) : Imf::OStream(path.c_str()) {}
  void write(const char source[], int count) override {
    if (position_ + uint64_t(count) > bytes.size()) bytes.resize(position_ + uint64_t(count));
    std::memcpy(bytes.data() + position_, source, size_t(count));
    position_ += uint64_t(count);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = position; }
  std::vector<uint8_t> bytes;

 private:
  uint64_t position_ = 0;
};

// Which channels to read, in order: R,G,B(,A) when present, else Y(,A), else a lone channel.
std::vector<std::string> channelsToRead(const std::string& path, const Imf::ChannelList& list) {
  auto has = [&](const char* name) { return list.findChannel(name) != nullptr; };
  std::vector<std::string> names;
  if (has("R") && has("G") && has("B")) names = {"R", "G", "B"};
  else if (has("Y")) names = {"Y"};
  if (!names.empty() && has("A")) names.push_back("A");
  if (names.empty()) {
    std::string all;
    int count = 0;
    for (auto it = list.begin(); it != list.end(); ++it, ++count) all += std::string(all.empty() ? "" : ", ") + it.name();
    if (count == 1) return {all};
    throw LoadError("OpenEXR file '" + path + "' has no R,G,B or Y channels (it has: " +
                    (all.empty() ? std::string("none") : all) + ")");
  }
  for (const std::string& name : names)
    if (list.findChannel(name)->xSampling != 1 || list.findChannel(name)->ySampling != 1)
      throw LoadError("OpenEXR file '" + path + "': subsampled channel '" + name + "' is not supported");
  return names;
}

std::vector<std::string> channelNamesFor(const std::string& path, int channels) {
  switch (channels) {
    case 1: return {"Y"};
    case 2: return {"Y", "A"};
    case 3: return {"R", "G", "B"};
    case 4: return {"R", "G", "B", "A"};
    default:
      throw LoadError("cannot write '" + path + "': an image with " + std::to_string(channels) +
                      " channels has no OpenEXR channel naming (1 to 4 are supported)");
  }
}

}  // namespace

namespace image_io {

Image readEXRFile(const std::string& path) {
  const std::vector<uint8_t> bytes = readFileBytes(path);
  try {
    MemoryInputStream stream(path, bytes);
    Imf::InputFile file(stream);
    if (!file.isComplete()) throw LoadError("OpenEXR file '" + path + "' is truncated (incomplete pixel data)");
    const Imath::Box2i window = file.header().dataWindow();
    const std::vector<std::string> names = channelsToRead(path, file.header().channels());
    // The header alone claims the size: at most 2^30 bytes of float samples (a texture larger
    // than any scene's), so that a small hostile file cannot ask for gigabytes (found by the
    // bitmap fuzz target: a 886-byte file asked for 16 GB).
    const int64_t width = int64_t(window.max.x) - window.min.x + 1, height = int64_t(window.max.y) - window.min.y + 1;
    if (width < 1 || height < 1 || double(width) * double(height) * double(names.size()) * sizeof(float) > 0x1p30)
      throw LoadError("OpenEXR file '" + path + "' claims " + std::to_string(width) + " x " + std::to_string(height) +
                      " pixels of " + std::to_string(names.size()) + " channels: more than 1 GiB of samples");
    Image image(int(width), int(height), int(names.size()));
    const size_t xStride = sizeof(float) * names.size(), yStride = xStride * size_t(image.width);
    Imf::FrameBuffer frameBuffer;
    for (size_t c = 0; c < names.size(); ++c)
      frameBuffer.insert(names[c], Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, window, xStride, yStride));
    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    throw LoadError("cannot read OpenEXR file '" + path + "': " + e.what());
  }
}

}  // namespace image_io

ImageMetadata readEXRMetadata(const std::string& path) {
  const std::vector<uint8_t> bytes = image_io::readFileBytes(path);
  try {
    MemoryInputStream stream(path, bytes);
    Imf::InputFile file(stream);
    ImageMetadata metadata;
    for (auto it = file.header().begin(); it != file.header().end(); ++it)
      if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        metadata.emplace_back(it.name(), text->value());
    return metadata;
  } catch (const std::exception& e) {
    throw LoadError("cannot read OpenEXR header of '" + path + "': " + e.what());
  }
}

void writeEXR(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * image.height * image.channels)
    throw LoadError("cannot write '" + path + "': the image is empty or its pixel buffer has the wrong size");
  const std::vector<std::string> names = channelNamesFor(path, image.channels);
  MemoryOutputStream stream(path);
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const std::string& name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    for (const auto& [key, value] : metadata) {
      // Overwriting a standard attribute (channels, compression, ...) would corrupt the file.
      if (header.find(key) != header.end())
        throw LoadError("cannot write '" + path + "': metadata key '" + key + "' is a standard OpenEXR attribute");
      header.insert(key, Imf::StringAttribute(value));
    }
    // The OutputFile writes its offset table when destroyed, hence the inner scope.
    {
      Imf::OutputFile file(stream, header);
      const size_t xStride = sizeof(float) * names.size(), yStride = xStride * size_t(image.width);
      Imf::FrameBuffer frameBuffer;
      char* base = reinterpret_cast<char*>(const_cast<float*>(image.pixels.data()));
      for (size_t c = 0; c < names.size(); ++c)
        frameBuffer.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride, yStride));
      file.setFrameBuffer(frameBuffer);
      file.writePixels(image.height);
    }
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    throw LoadError("cannot encode OpenEXR file '" + path + "': " + e.what());
  }
  image_io::writeFileAtomically(path, stream.bytes);
}

}  // namespace lp
