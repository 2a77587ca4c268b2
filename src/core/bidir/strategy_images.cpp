#include "core/bidir/strategy_images.h"
#include <cmath>

namespace lp {
namespace bidir {

void StrategyImages::configure(const Film& film, int maxLength, std::vector<std::string> parts) {
  offset_ = film.cropOffset();
  size_ = film.cropSize();
  maxLength_ = maxLength;
  splatScale_ = film.lightImageScale();
  parts_ = maxLength > 0 ? std::move(parts) : std::vector<std::string>{};
  buffers_.clear();
  partBuffers_.clear();
}

// Length k = s + t - 1 has the strategies s = 0 .. k (t = k + 1 - s >= 1); lengths are stored
// one after the other: length k starts at sum_{j<k} (j + 1) = k (k + 1) / 2 - 1.
int StrategyImages::strategyIndex(int s, int t) const {
  const int k = s + t - 1;
  if (k < 1 || k > maxLength_ || t < 1 || s < 0) return -1;
  return k * (k + 1) / 2 - 1 + s;
}
int StrategyImages::strategyCount() const { return (maxLength_ + 1) * (maxLength_ + 2) / 2 - 1; }

void StrategyImages::add(int s, int t, const Point2& raster, const Spectrum& weightedValue,
                         const Spectrum& unweightedValue, bool splat) const {
  const Spectrum weighted = splat ? weightedValue * splatScale_ : weightedValue;
  const Spectrum unweighted = splat ? unweightedValue * splatScale_ : unweightedValue;
  const int idx = strategyIndex(s, t);
  if (idx < 0) return;
  const int x = int(std::floor(raster.x)) - offset_.x, y = int(std::floor(raster.y)) - offset_.y;
  if (x < 0 || y < 0 || x >= size_.x || y >= size_.y) return;
  std::vector<double>& buf = buffers_.local();
  const size_t pixels = size_t(size_.x) * size_.y;
  if (buf.empty()) buf.assign(size_t(strategyCount()) * 2 * pixels * 3, 0.0);
  const size_t base = ((size_t(idx) * 2) * pixels + size_t(y) * size_.x + x) * 3;
  const size_t baseU = base + pixels * 3;
  for (int c = 0; c < 3; ++c) {
    buf[base + c] += weighted[c];
    buf[baseU + c] += unweighted[c];
  }
}

void StrategyImages::addToPart(int part, const Point2& raster, const Spectrum& weightedValue, bool splat) const {
  if (part < 0 || part >= int(parts_.size())) return;
  const Spectrum weighted = splat ? weightedValue * splatScale_ : weightedValue;
  const int x = int(std::floor(raster.x)) - offset_.x, y = int(std::floor(raster.y)) - offset_.y;
  if (x < 0 || y < 0 || x >= size_.x || y >= size_.y) return;
  std::vector<double>& buf = partBuffers_.local();
  const size_t pixels = size_t(size_.x) * size_.y;
  if (buf.empty()) buf.assign(parts_.size() * pixels * 3, 0.0);
  const size_t base = (size_t(part) * pixels + size_t(y) * size_.x + x) * 3;
  for (int c = 0; c < 3; ++c) buf[base + c] += weighted[c];
}

Image StrategyImages::merged(const tbb::enumerable_thread_specific<std::vector<double>>& buffers, size_t offset,
                             double scale) const {
  const size_t n = size_t(size_.x) * size_.y * 3;
  std::vector<double> sum(n, 0.0);
  for (const std::vector<double>& buf : buffers) {
    if (buf.empty()) continue;
    const double* src = buf.data() + offset;
    for (size_t i = 0; i < n; ++i) sum[i] += src[i];
  }
  Image img(size_.x, size_.y, 3);
  for (size_t i = 0; i < n; ++i) img.pixels[i] = float(sum[i] * scale);
  return img;
}

std::vector<std::pair<std::string, Image>> StrategyImages::images(uint32_t passes) const {
  std::vector<std::pair<std::string, Image>> out;
  if (!enabled()) return out;
  const size_t pixels = size_t(size_.x) * size_.y;
  const double scale = passes ? 1.0 / double(passes) : 0.0;
  for (int k = 1; k <= maxLength_; ++k)
    for (int s = 0; s <= k; ++s) {
      const int t = k + 1 - s;
      const size_t idx = size_t(strategyIndex(s, t));
      for (int kind = 0; kind < 2; ++kind)
        out.emplace_back("s" + std::to_string(s) + "-t" + std::to_string(t) + (kind == 0 ? "-weighted" : "-unweighted"),
                         merged(buffers_, (idx * 2 + size_t(kind)) * pixels * 3, scale));
    }
  for (size_t p = 0; p < parts_.size(); ++p)
    out.emplace_back("part-" + parts_[p], merged(partBuffers_, p * pixels * 3, scale));
  return out;
}

}  // namespace bidir
}  // namespace lp
