// Helpers of the image tests: a scratch folder per test and synthetic images.
#pragma once
#include "core/image/image.h"
#include "common/scratch.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace imagetest {

// A per-test scratch folder (tests/common/scratch.h).
struct ScratchDir : lptest::ScratchDir {
  ScratchDir() : lptest::ScratchDir("image") {}
};

inline std::vector<uint8_t> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes, size_t count) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(count));
}

// A smooth, strictly positive test picture with some structure in every channel.
inline float truthValue(int x, int y, int c, int width, int height) {
  const float u = (x + 0.5f) / width, v = (y + 0.5f) / height;
  return 0.2f + 0.5f * u * v + 0.3f * std::sin(3.f * u + 2.f * v + float(c)) * std::sin(3.f * u + 2.f * v + float(c)) ;
}

inline lp::Image truthImage(int width, int height) {
  lp::Image image(width, height, 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = truthValue(x, y, c, width, height);
  return image;
}

// A "render" of the truth: independent Gaussian noise of standard deviation noise * sqrt(truth)
// per pixel (the variance of a Monte Carlo estimate grows with the pixel's value).
inline lp::Image noisyRender(const lp::Image& truth, double noise, uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  lp::Image image = truth;
  for (float& value : image.pixels) {
    // Box-Muller, written out so the numbers do not depend on the standard library's normal.
    const double u1 = 1.0 - uniform(engine), u2 = uniform(engine);
    const double gaussian = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    value = float(value + noise * std::sqrt(value) * gaussian);
  }
  return image;
}

inline lp::Image scaled(lp::Image image, float factor) {
  for (float& value : image.pixels) value *= factor;
  return image;
}

}  // namespace imagetest
