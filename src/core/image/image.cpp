// Image helpers, the sRGB curve, and the format dispatch by file extension.
#include "core/image/image.h"
#include "core/error.h"
#include "core/image/image_io_internal.h"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sys/mman.h>

namespace lp {

void adviseHugePages(void* p, size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr uintptr_t Huge = uintptr_t(2) << 20;
  if (!p || bytes < 2 * Huge) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + Huge - 1) & ~(Huge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(Huge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only: errors ignored
#else
  (void)p;
  (void)bytes;
#endif
}

Spectrum Image::rgb(int x, int y) const {
  if (channels >= 3) return Spectrum(at(x, y, 0), at(x, y, 1), at(x, y, 2));
  return Spectrum(at(x, y, 0));  // grey (or grey + alpha)
}

// IEC 61966-2-1:1999, section 5.2 (decoding) and 5.3 (encoding): a linear segment near black
// joined to a 2.4 power curve.
float srgbToLinear(float v) {
  if (v <= 0.04045f) return v / 12.92f;
  return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float v) {
  if (v <= 0.0031308f) return 12.92f * v;
  return 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

Image readImage(const std::string& path) {
  const std::string extension = image_io::lowerCaseExtension(path);
  if (extension == "exr") return image_io::readEXRFile(path);
  if (extension == "png" || extension == "jpg" || extension == "jpeg" || extension == "hdr")
    return image_io::readStbFile(path, extension);
  throw LoadError("cannot read image file '" + path + "': unknown extension '" + extension +
                  "' (supported: .exr, .png, .jpg, .jpeg, .hdr)");
}

Image readSceneImage(const std::string& path, const SourceLocation& where) {
  Image image;
  try {
    image = readImage(path);
  } catch (const LoadError& e) {
    throw LoadError(where, e.what());
  }
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float v = image.pixels[i];
    if (!std::isfinite(v) || v < 0.f) {
      const size_t texel = i / size_t(std::max(1, image.channels));
      throw LoadError(where, "\"" + path + "\": texel (" + std::to_string(texel % size_t(image.width)) + ", " +
                                 std::to_string(texel / size_t(image.width)) + ") is " + std::to_string(v) +
                                 "; a texture or environment map needs finite, non-negative values");
    }
  }
  return image;
}

void writeImage(const std::string& path, const Image& image, const ImageMetadata& metadata) {
  const std::string extension = image_io::lowerCaseExtension(path);
  if (extension == "exr") return writeEXR(path, image, metadata);
  if (extension == "png") return writePNG(path, image);
  throw LoadError("cannot write image file '" + path + "': unknown extension '" + extension +
                  "' (supported: .exr, .png)");
}

}  // namespace lp
