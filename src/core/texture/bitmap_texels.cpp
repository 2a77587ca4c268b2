#include "core/texture/bitmap_texels.h"
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <cmath>

namespace lp {

bool parseWrapMode(const std::string& name, WrapMode& mode) {
  if (name == "repeat") mode = WrapMode::Repeat;
  else if (name == "mirror") mode = WrapMode::Mirror;
  else if (name == "clamp") mode = WrapMode::Clamp;
  else if (name == "zero" || name == "black") mode = WrapMode::Zero;
  else if (name == "one" || name == "white") mode = WrapMode::One;
  else return false;
  return true;
}

const char* wrapModeName(WrapMode mode) {
  switch (mode) {
    case WrapMode::Repeat: return "repeat";
    case WrapMode::Mirror: return "mirror";
    case WrapMode::Clamp: return "clamp";
    case WrapMode::Zero: return "zero";
    case WrapMode::One: return "one";
  }
  return "?";
}

float decodeStoredValue(float value, float gamma) {
  if (gamma == -1.f) return srgbToLinear(value);
  if (gamma == 1.f) return value;
  // A negative stored value has no power; keep its sign so garbage stays visible, not NaN.
  return std::copysign(std::pow(std::abs(value), gamma), value);
}

void linearizeImage(Image& image, float gamma) {
  float effective = gamma;
  if (effective == 0.f) effective = image.displayEncoded ? -1.f : 1.f;
  if (effective == 1.f) {
    image.displayEncoded = false;
    return;
  }
  // Grey + alpha and RGBA keep their coverage channel linear, as Mitsuba does.
  const bool hasAlpha = image.channels == 2 || image.channels == 4;
  const size_t c = size_t(image.channels);
  // 8-bit files hold only the values k / 255: their decoded values come from a table of 256
  // (pow was most of a textured scene's load time). A value is looked up only when it equals
  // the table's input exactly, so every texel is the same float as without the table.
  float in8[256], out8[256];
  for (int k = 0; k < 256; ++k) {
    in8[k] = float(k) * (1.f / 255.f);  // as the 8-bit readers scale (stb_io.cpp)
    out8[k] = decodeStoredValue(in8[k], effective);
  }
  const size_t colourChannels = hasAlpha ? c - 1 : c;
  // Each value on its own, so the parallel loop gives the very floats of a sequential one.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, image.pixels.size() / c, 16384), [&](const auto& texels) {
    for (size_t t = texels.begin(); t != texels.end(); ++t)
      for (size_t k = 0; k < colourChannels; ++k) {
        float& value = image.pixels[t * c + k];
        // The table entry value would come from if it is k / 255 (a guess that the comparison
        // below checks, so any other value takes the exact path).
        const float scaled = value * 255.f + 0.5f;
        const int entry = scaled >= 0.f && scaled < 256.f ? int(scaled) : 0;
        value = in8[entry] == value ? out8[entry] : decodeStoredValue(value, effective);
      }
  });
  image.displayEncoded = false;
}

int wrapTexelIndex(int index, int size, WrapMode mode) {
  if (index >= 0 && index < size) return index;
  switch (mode) {
    case WrapMode::Repeat: {
      const int m = index % size;
      return m < 0 ? m + size : m;
    }
    case WrapMode::Mirror: {
      // Period 2*size: 0..size-1 forwards, then size-1..0 backwards.
      int m = index % (2 * size);
      if (m < 0) m += 2 * size;
      return m < size ? m : 2 * size - 1 - m;
    }
    case WrapMode::Clamp: return index < 0 ? 0 : size - 1;
    case WrapMode::Zero: return -1;
    case WrapMode::One: return -2;
  }
  return -1;
}

TexelGrid::TexelGrid(Image image) : image_(std::move(image)) {}

void TexelGrid::fetch(int x, int y, WrapMode wrapU, WrapMode wrapV, float* out) const {
  const int xi = wrapTexelIndex(x, image_.width, wrapU);
  const int yi = wrapTexelIndex(y, image_.height, wrapV);
  const int c = image_.channels;
  if (xi < 0 || yi < 0) {
    // Zero wins over one when both axes leave the grid in different modes.
    const float fill = (xi == -1 || yi == -1) ? 0.f : 1.f;
    for (int k = 0; k < c; ++k) out[k] = fill;
    return;
  }
  const float* texel = &image_.pixels[(size_t(yi) * image_.width + xi) * c];
  for (int k = 0; k < c; ++k) out[k] = texel[k];
}

void TexelGrid::bilinear(const Point2& uv, WrapMode wrapU, WrapMode wrapV, float* out) const {
  const int c = image_.channels;
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
    for (int k = 0; k < c; ++k) out[k] = 0.f;
    return;
  }
  // Continuous texel coordinates with texel centres on integers.
  const float fx = uv.x * float(image_.width) - 0.5f, fy = uv.y * float(image_.height) - 0.5f;
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float tx = fx - x0f, ty = fy - y0f;
  const int x0 = int(x0f), y0 = int(y0f);
  float t00[4], t10[4], t01[4], t11[4];
  fetch(x0, y0, wrapU, wrapV, t00);
  fetch(x0 + 1, y0, wrapU, wrapV, t10);
  fetch(x0, y0 + 1, wrapU, wrapV, t01);
  fetch(x0 + 1, y0 + 1, wrapU, wrapV, t11);
  for (int k = 0; k < c; ++k)
    out[k] = (1.f - ty) * ((1.f - tx) * t00[k] + tx * t10[k]) + ty * ((1.f - tx) * t01[k] + tx * t11[k]);
}

void TexelGrid::nearest(const Point2& uv, WrapMode wrapU, WrapMode wrapV, float* out) const {
  const int c = image_.channels;
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
    for (int k = 0; k < c; ++k) out[k] = 0.f;
    return;
  }
  fetch(int(std::floor(uv.x * float(image_.width))), int(std::floor(uv.y * float(image_.height))), wrapU, wrapV, out);
}

std::vector<float> TexelGrid::channelMeans() const {
  const int c = image_.channels;
  // Texel by texel in order, one running sum per channel in registers: the order of the
  // additions, and so the mean to the last bit, is that of every earlier version.
  double sums[4] = {0.0, 0.0, 0.0, 0.0};
  const float* p = image_.pixels.data();
  for (size_t t = 0, n = image_.pixels.size() / size_t(c); t < n; ++t, p += c)
    for (int k = 0; k < c && k < 4; ++k) sums[k] += p[k];
  const double n = double(image_.width) * double(image_.height);
  std::vector<float> means(c, 0.f);
  for (int k = 0; k < c; ++k) means[k] = n > 0 ? float(sums[k] / n) : 0.f;
  return means;
}

std::vector<float> TexelGrid::channelMaxima() const {
  const int c = image_.channels;
  float largest[4] = {-Infinity, -Infinity, -Infinity, -Infinity};
  const float* p = image_.pixels.data();
  for (size_t t = 0, n = image_.pixels.size() / size_t(c); t < n; ++t, p += c)
    for (int k = 0; k < c && k < 4; ++k) largest[k] = std::max(largest[k], p[k]);
  std::vector<float> maxima(largest, largest + c);
  return maxima;
}

}  // namespace lp
