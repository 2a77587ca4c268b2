// Image metrics, block averages and difference images (formulas in compare.h).
#include "metrics/compare.h"
#include "core/error.h"
#include <algorithm>
#include <cmath>

namespace lp {

namespace {

std::string shapeOf(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height) + " with " +
         std::to_string(image.channels) + (image.channels == 1 ? " channel" : " channels");
}

void requirePixels(const Image& image, const std::string& name) {
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
      image.pixels.size() != size_t(image.width) * image.height * image.channels)
    throw LoadError("image '" + name + "' is empty or its pixel buffer does not match its size");
}

}  // namespace

int colourChannels(const Image& image) { return image.channels >= 3 ? 3 : 1; }

void requireSameShape(const Image& a, const std::string& nameA, const Image& b, const std::string& nameB) {
  requirePixels(a, nameA);
  requirePixels(b, nameB);
  if (a.width != b.width || a.height != b.height || colourChannels(a) != colourChannels(b))
    throw LoadError("images differ in size: '" + nameA + "' is " + shapeOf(a) + ", '" + nameB + "' is " + shapeOf(b));
}

ImageMetrics compareImages(const Image& a, const Image& b, const std::string& nameA, const std::string& nameB) {
  requireSameShape(a, nameA, b, nameB);
  ImageMetrics m;
  m.width = a.width;
  m.height = a.height;
  m.channels = colourChannels(a);
  m.meanA.assign(size_t(m.channels), 0.0);
  m.meanB.assign(size_t(m.channels), 0.0);
  double sumSquared = 0, sumRelative = 0, sumAbsolute = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < m.channels; ++c) {
        const double va = a.at(x, y, c), vb = b.at(x, y, c), error = va - vb;
        if (!std::isfinite(va)) ++m.nonFiniteValues;
        if (!std::isfinite(vb)) ++m.nonFiniteValues;
        sumSquared += error * error;
        sumRelative += error * error / (vb * vb + RelativeMseEpsilon);
        sumAbsolute += std::abs(error);
        // std::max would drop a NaN; keep it visible.
        m.maxAbsError = std::isnan(error) || std::abs(error) > m.maxAbsError ? std::abs(error) : m.maxAbsError;
        m.meanA[size_t(c)] += va;
        m.meanB[size_t(c)] += vb;
      }
  const double pixels = double(a.width) * a.height, values = pixels * m.channels;
  m.mse = sumSquared / values;
  m.rmse = std::sqrt(m.mse);
  m.relativeMse = sumRelative / values;
  m.mae = sumAbsolute / values;
  for (int c = 0; c < m.channels; ++c) {
    m.meanA[size_t(c)] /= pixels;
    m.meanB[size_t(c)] /= pixels;
  }
  return m;
}

std::vector<double> channelMeans(const Image& image) {
  requirePixels(image, "image");
  const int channels = colourChannels(image);
  std::vector<double> means(size_t(channels), 0.0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < channels; ++c) means[size_t(c)] += image.at(x, y, c);
  for (double& mean : means) mean /= double(image.width) * image.height;
  return means;
}

Image blockAverage(const Image& image, int blockSize) {
  if (blockSize < 1) throw LoadError("block size must be at least 1 (got " + std::to_string(blockSize) + ")");
  requirePixels(image, "image");
  const int blocksX = (image.width + blockSize - 1) / blockSize, blocksY = (image.height + blockSize - 1) / blockSize;
  Image blocks(blocksX, blocksY, image.channels);
  std::vector<double> sums(size_t(image.channels));
  for (int by = 0; by < blocksY; ++by)
    for (int bx = 0; bx < blocksX; ++bx) {
      const int x0 = bx * blockSize, x1 = std::min(image.width, x0 + blockSize);
      const int y0 = by * blockSize, y1 = std::min(image.height, y0 + blockSize);
      std::fill(sums.begin(), sums.end(), 0.0);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int c = 0; c < image.channels; ++c) sums[size_t(c)] += image.at(x, y, c);
      const double count = double(x1 - x0) * (y1 - y0);
      for (int c = 0; c < image.channels; ++c) blocks.at(bx, by, c) = float(sums[size_t(c)] / count);
    }
  return blocks;
}

Image absoluteDifference(const Image& a, const Image& b, const std::string& nameA, const std::string& nameB) {
  requireSameShape(a, nameA, b, nameB);
  Image difference(a.width, a.height, colourChannels(a));
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < difference.channels; ++c)
        difference.at(x, y, c) = float(std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c))));
  return difference;
}

Image scaledAverage(const Image& a, const Image& b, double scale) {
  requireSameShape(a, "first image", b, "second image");
  Image average(a.width, a.height, colourChannels(a));
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < average.channels; ++c)
        average.at(x, y, c) = float(scale * 0.5 * (double(a.at(x, y, c)) + double(b.at(x, y, c))));
  return average;
}

}  // namespace lp
