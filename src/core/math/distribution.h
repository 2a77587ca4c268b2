// Discrete and piecewise-constant distributions used for light selection, triangle selection
// and environment-map importance sampling.
#pragma once
#include "core/math/vec.h"
#include <vector>

namespace lp {

class DiscreteDistribution {
 public:
  DiscreteDistribution() = default;
  explicit DiscreteDistribution(const std::vector<float>& weights) { build(weights); }
  void build(const std::vector<float>& weights);

  size_t size() const { return pmf_.size(); }
  bool empty() const { return total_ <= 0.0; }
  double total() const { return total_; }
  float pmf(size_t i) const { return pmf_[i]; }
  // Returns the index; `u` is re-used: on return it is uniform in [0,1) again.
  size_t sampleReuse(float& u) const;
  size_t sample(float u) const { return sampleReuse(u); }

 private:
  std::vector<float> pmf_;
  std::vector<double> cdf_;  // cdf_[i] = sum of pmf over [0, i); size n + 1
  double total_ = 0.0;
};

// Piecewise-constant density on [0,1]^2 (rows by columns), sampled by marginal then conditional.
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(const std::vector<float>& values, int width, int height);
  // Returns a point in [0,1)^2 and its density with respect to area on the unit square.
  Point2 sample(const Point2& u, float& pdf) const;
  float pdf(const Point2& p) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<DiscreteDistribution> rows_;
  DiscreteDistribution marginal_;
};

}  // namespace lp
