// In-memory float images and their files: OpenEXR (float32, with metadata), PNG (sRGB,
// tonemapped), and the texture formats (PNG, JPEG, EXR, Radiance HDR).
#pragma once
#include "core/error.h"
#include "core/math/vec.h"
#include <string>
#include <utility>
#include <vector>

namespace lp {

// Asks the kernel to back the whole 2 MiB pages inside [p, p + bytes) with transparent huge
// pages, for buffers of several MiB (no effect on small ones, nor where the kernel says no).
void adviseHugePages(void* p, size_t bytes);
// v resized to n zeroed values, its memory advised as above before the zeros touch it: a 2000 x
// 3008 texture is 72 MB of floats, which in 4 KiB pages took 18000 page faults, a third of
// veach-ajar's load time on a virtual machine (docs/performance.md).
template <class T>
void resizeZeroed(std::vector<T>& v, size_t n) {
  v.clear();
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  v.resize(n);
}

struct Image {
  int width = 0, height = 0, channels = 3;
  std::vector<float> pixels;  // row-major, top row first, `channels` floats per pixel
  // True when the values are display-encoded (8-bit PNG/JPEG as stored): the bitmap texture
  // decides how to linearise them (Mitsuba's `gamma` parameter).
  bool displayEncoded = false;

  Image() = default;
  Image(int w, int h, int c = 3) : width(w), height(h), channels(c) { resizeZeroed(pixels, size_t(w) * h * c); }
  float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
  Spectrum rgb(int x, int y) const;
};

using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

// Reads .exr, .png, .jpg/.jpeg, .hdr (by extension, case-insensitive). Greyscale files give one
// channel, RGBA four. Throws LoadError naming the file for a missing, unreadable or truncated file.
Image readImage(const std::string& path);
// An image a scene uses as a texture or an environment map: read as readImage does, every
// failure a LoadError at `where` (the filename parameter), and a texel that is not finite or is
// negative refused there too (it would turn into NaN or a silently wrong image later).
Image readSceneImage(const std::string& path, const SourceLocation& where);

// Writes float32 RGB (or the image's channels) with string attributes. The file is written to a
// temporary name beside the target and renamed, so a half-written file never replaces a good one.
void writeEXR(const std::string& path, const Image& image, const ImageMetadata& metadata = {});
// Writes 8-bit sRGB: value * exposure, clamped to [0,1], sRGB-encoded. Same atomic rename.
void writePNG(const std::string& path, const Image& image, float exposure = 1.f);
// Writes by extension (.exr or .png).
void writeImage(const std::string& path, const Image& image, const ImageMetadata& metadata = {});

// sRGB transfer functions (IEC 61966-2-1).
float srgbToLinear(float v);
float linearToSrgb(float v);

}  // namespace lp
