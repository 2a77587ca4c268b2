// The image mean of one channel and its standard error, estimated from the spread of the
// pixels: for a scene that every pixel sees alike (the furnace) the pixels are independent
// estimates of one value, so their spread measures the noise of their mean.
#pragma once
#include "core/image/image.h"
#include <algorithm>
#include <cmath>

namespace lptest {

struct MeanAndError {
  double mean = 0, standardError = 0;
};

inline MeanAndError pixelMeanAndError(const lp::Image& img, int channel) {
  const size_t n = size_t(img.width) * img.height;
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double v = img.pixels[i * img.channels + channel];
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / double(n);
  const double variance = std::max(0.0, sum2 / double(n) - mean * mean);
  return {mean, std::sqrt(variance / double(n))};
}

// Two renders of scenes that should look alike, compared value by value: the mean of the
// differences a - b over every pixel and channel, its standard error from their spread (the
// image's structure cancels in the differences, so a small bias stands far out of the noise),
// and the mean of b.
struct PairedDifference {
  double mean = 0, standardError = 0, reference = 0;
  double z() const { return standardError > 0 ? mean / standardError : (mean == 0 ? 0 : INFINITY); }
  double relative() const { return mean / reference; }
};

inline PairedDifference pairedDifference(const lp::Image& a, const lp::Image& b) {
  const size_t n = a.pixels.size();
  double sum = 0, sum2 = 0, ref = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = double(a.pixels[i]) - double(b.pixels[i]);
    sum += d;
    sum2 += d * d;
    ref += b.pixels[i];
  }
  PairedDifference out;
  out.mean = sum / double(n);
  out.standardError = std::sqrt(std::max(0.0, sum2 / double(n) - out.mean * out.mean) / double(n - 1));
  out.reference = ref / double(n);
  return out;
}

}  // namespace lptest
