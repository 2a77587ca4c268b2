#include "core/math/distribution.h"
#include <algorithm>

namespace lp {

void DiscreteDistribution::build(const std::vector<float>& weights) {
  const size_t n = weights.size();
  cdf_.assign(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + std::max(0.f, weights[i]);
  total_ = cdf_[n];
  pmf_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    pmf_[i] = total_ > 0 ? float(std::max(0.f, weights[i]) / total_) : 0.f;
    cdf_[i + 1] = total_ > 0 ? cdf_[i + 1] / total_ : double(i + 1) / double(n);
  }
  if (n) cdf_[n] = 1.0;
}

size_t DiscreteDistribution::sampleReuse(float& u) const {
  // One entry (the choice among a scene's emitters when it has one): the search below would
  // return 0 and leave u as it is ((u - 0) / 1 in double, rounded back to the same float).
  if (pmf_.size() == 1) return 0;
  // First index whose cdf_[i+1] > u; entries with zero probability are never chosen.
  const double target = double(u);
  auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), target);
  size_t i = size_t(std::min<ptrdiff_t>(it - cdf_.begin() - 1, ptrdiff_t(pmf_.size()) - 1));
  while (i > 0 && pmf_[i] == 0.f) --i;
  while (i + 1 < pmf_.size() && pmf_[i] == 0.f) ++i;
  const double width = cdf_[i + 1] - cdf_[i];
  u = width > 0 ? float(std::clamp((target - cdf_[i]) / width, 0.0, double(OneMinusEpsilon))) : 0.f;
  return i;
}

Distribution2D::Distribution2D(const std::vector<float>& values, int width, int height)
    : width_(width), height_(height) {
  std::vector<float> rowSums(height, 0.f);
  rows_.reserve(height);
  for (int y = 0; y < height; ++y) {
    std::vector<float> row(values.begin() + size_t(y) * width, values.begin() + size_t(y + 1) * width);
    rows_.emplace_back(row);
    rowSums[y] = float(rows_.back().total());
  }
  marginal_.build(rowSums);
}

Point2 Distribution2D::sample(const Point2& u, float& pdf) const {
  float uy = u.y, ux = u.x;
  const size_t y = marginal_.sampleReuse(uy);
  const size_t x = rows_[y].sampleReuse(ux);
  pdf = marginal_.pmf(y) * rows_[y].pmf(x) * float(width_) * float(height_);
  return {(float(x) + ux) / float(width_), (float(y) + uy) / float(height_)};
}

float Distribution2D::pdf(const Point2& p) const {
  const int x = std::clamp(int(p.x * width_), 0, width_ - 1);
  const int y = std::clamp(int(p.y * height_), 0, height_ - 1);
  return marginal_.pmf(y) * rows_[y].pmf(x) * float(width_) * float(height_);
}

}  // namespace lp
