#include "pilot.h"
#include "core/integrator/integrator.h"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace lp {
namespace pcbpt {

namespace {
// 2^32 units per unit of luminance: values far below a pixel's noise still count, and a sum
// stays below 2^62 up to 2^30 (clamped beyond, and counted).
constexpr double FixedScale = 4294967296.0;
constexpr double FixedLimit = 1073741824.0;
}  // namespace

std::string Candidate::label() const {
  if (!cache) return "bdpt";
  std::ostringstream os;
  os << "cache, innerCount " << innerCount;
  return os.str();
}

PilotTally::PilotTally(const Vec2i& cropOffset, const Vec2i& cropSize, int step, size_t candidates)
    : offset_(cropOffset), size_(cropSize), step_(std::max(1, step)), candidates_(candidates) {
  // Half a step in, or the crop's last pixel where the crop is narrower than that.
  start_ = Vec2i(std::min(step_ / 2, size_.x - 1), std::min(step_ / 2, size_.y - 1));
  columns_ = (size_.x - start_.x + step_ - 1) / step_;
  for (int y = start_.y; y < size_.y; y += step_)
    for (int x = start_.x; x < size_.x; x += step_) pixels_.push_back(offset_ + Vec2i(x, y));
  const size_t cells = pixels_.size() * candidates_;
  sums_.reset(new std::atomic<int64_t>[cells]);
  for (size_t i = 0; i < cells; ++i) sums_[i].store(0, std::memory_order_relaxed);
  first_.assign(cells, 0.0);
  second_.assign(cells, 0.0);
}

long PilotTally::indexOf(const Point2& raster) const {
  const double fx = std::floor(double(raster.x)) - offset_.x, fy = std::floor(double(raster.y)) - offset_.y;
  if (!(fx >= start_.x && fy >= start_.y && fx < size_.x && fy < size_.y)) return -1;
  const int x = int(fx) - start_.x, y = int(fy) - start_.y;
  if (x % step_ != 0 || y % step_ != 0) return -1;
  return long(y / step_) * columns_ + x / step_;
}

void PilotTally::add(size_t pixel, size_t candidate, double luminance) {
  if (!(luminance > 0.0)) return;
  if (luminance > FixedLimit) {
    luminance = FixedLimit;
    clamped_.fetch_add(1, std::memory_order_relaxed);
  }
  sums_[pixel * candidates_ + candidate].fetch_add(int64_t(luminance * FixedScale), std::memory_order_relaxed);
}

void PilotTally::endPass() {
  const size_t cells = pixels_.size() * candidates_;
  for (size_t i = 0; i < cells; ++i) {
    const double v = double(sums_[i].exchange(0, std::memory_order_relaxed)) / FixedScale;
    first_[i] += v;
    second_[i] += v * v;
  }
  ++passes_;
}

double PilotTally::variance(size_t candidate) const {
  if (passes_ < 2) return 0.0;
  const double n = double(passes_);
  double sum = 0.0;
  for (size_t p = 0; p < pixels_.size(); ++p) {
    const size_t i = p * candidates_ + candidate;
    sum += std::max(0.0, (second_[i] - first_[i] * first_[i] / n) / (n - 1.0));
  }
  return sum / double(pixels_.size());
}

double PilotTally::mean(size_t candidate) const {
  if (passes_ < 1) return 0.0;
  double sum = 0.0;
  for (size_t p = 0; p < pixels_.size(); ++p) sum += first_[p * candidates_ + candidate];
  return sum / (double(pixels_.size()) * double(passes_));
}

PilotObserver::PilotObserver(PilotTally& tally, const std::vector<Candidate>& candidates,
                             const bidir::BidirOptions& options, float splatScale)
    : tally_(tally), candidates_(candidates), options_(options), splatScale_(splatScale),
      counts_(2 * bidir::MaxSubpathVertices + 2) {}

void PilotObserver::observeAt(int s, int t, const Spectrum& value, const bidir::MisPath& mis, double,
                              const Point2& raster, bool splat) {
  const bool inner = s >= 2 && t >= 2;
  if (options_.innerOnly && !inner) return;
  long pixel = long(pixel_);
  double lum = double(luminance(value));
  if (splat) {
    pixel = tally_.indexOf(raster);
    lum *= double(splatScale_);
  }
  if (pixel < 0 || !std::isfinite(lum) || !(lum > 0.0)) return;
  // The weights under every candidate's counts from one sweep: inner counts one here.
  const double* ones = bidir::StrategyCounts{options_.lightImage, 1.0}.fill(mis.n, counts_.data());
  const bidir::MisTerms terms = bidir::misTerms(mis.vertices, mis.n, s, ones, options_.heuristic);
  for (size_t c = 0; c < candidates_.size(); ++c) {
    const Candidate& k = candidates_[c];
    // Which candidate makes this sample: the boundary strategies all of them; bdpt's own inner
    // connections the candidate without cache (every candidate in a pass whose cache is
    // unusable, which renders with bdpt's strategies); the cache's connections the others.
    bool takes = true;
    if (phase_ == Phase::BdptInner) takes = !k.cache || !cacheUsable_;
    else if (phase_ == Phase::Cache) takes = k.cache;
    if (!takes) continue;
    const double w = terms.weight(k.cache ? k.innerCount : 1.0, options_.heuristic);
    if (w > 0.0) tally_.add(size_t(pixel), c, lum * w);
  }
}

}  // namespace pcbpt
}  // namespace lp
