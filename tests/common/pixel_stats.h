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

}  // namespace lptest
