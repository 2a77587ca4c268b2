#include "core/cache/mixture_sampler.h"
#include <algorithm>

namespace lp {
namespace cache {

ConnectionMixture::ConnectionMixture(const CdfTable& table, const size_t* rows, const double* weights, int k,
                                     double uniformShare)
    : table_(table), k_(std::min(k, MaxNeighbours)), uniform_(k > 0 ? uniformShare : 1.0), pool_(table.poolSize()) {
  for (int i = 0; i < k_; ++i) {
    rows_[i] = rows[i];
    weights_[i] = weights[i];
  }
}

double ConnectionMixture::cdf(size_t j) const {
  if (j == 0) return 0.0;
  if (j >= pool_) return 1.0;
  double mixed = 0.0;
  for (int i = 0; i < k_; ++i) mixed += weights_[i] * table_.cdf(rows_[i], j);
  return (1.0 - uniform_) * mixed + uniform_ * (double(j) / double(pool_));
}

size_t ConnectionMixture::sample(double xi, double& q) const {
  // Largest j in [0, P) with Q(j) <= xi: Q(lo) <= xi < Q(hi) throughout.
  size_t lo = 0, hi = pool_;
  double qLo = 0.0, qHi = 1.0;
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    const double qMid = cdf(mid);
    if (qMid <= xi) {
      lo = mid;
      qLo = qMid;
    } else {
      hi = mid;
      qHi = qMid;
    }
  }
  q = qHi - qLo;
  return lo;
}

}  // namespace cache
}  // namespace lp
