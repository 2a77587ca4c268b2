#include "core/cache/mixture_sampler.h"
#include <algorithm>

namespace lp {
namespace cache {

ConnectionMixture::ConnectionMixture(const CdfTable& table, const size_t* rows, const double* weights, int k,
                                     double uniformShare)
    : pool_(table.poolSize()) {
  k = std::min(k, MaxNeighbours);
  double uniform = k > 0 ? uniformShare : 1.0;
  for (int i = 0; i < k; ++i) {
    const double w = (1.0 - uniformShare) * weights[i];
    if (table.isEmpty(rows[i])) {
      uniform += w;
    } else {
      rows_[k_] = table.row(rows[i]);
      scaledWeights_[k_++] = w * (1.0 / CdfTable::Scale);
    }
  }
  uniformPerIndex_ = pool_ > 0 ? uniform / double(pool_) : 0.0;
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
