#include "core/cache/mixture_sampler.h"
#include <algorithm>

namespace lp {
namespace cache {

ConnectionMixture::ConnectionMixture(const CdfTable& table, const size_t* rows, const double* weights, int k,
                                     double uniformShare)
    : table_(&table), pool_(table.poolSize()) {
  k = std::min(k, MaxNeighbours);
  double uniform = k > 0 ? uniformShare : 1.0;
  for (int i = 0; i < k; ++i) {
    const double w = (1.0 - uniformShare) * weights[i];
    if (table.isEmpty(rows[i])) {
      uniform += w;
    } else {
      rows_[k_] = rows[i];
      scaledWeights_[k_++] = w * (1.0 / CdfTable::Scale);
    }
  }
  uniformPerIndex_ = pool_ > 0 ? uniform / double(pool_) : 0.0;
}

double ConnectionMixture::blockCdf(size_t b) const {
  if (b < MemoBlocks && (blockKnown_[b / 64] >> (b % 64) & 1u)) return blockQ_[b];
  const double qb = combine(b * CdfTable::BlockSize, [&](int i) { return table_->blockStartValue(rows_[i], b); });
  if (b < MemoBlocks) {
    blockQ_[b] = qb;
    blockKnown_[b / 64] |= uint64_t(1) << (b % 64);
  }
  return qb;
}

size_t ConnectionMixture::sample(double xi, double& q) const {
  // Invariant: Q(lo) <= xi < Q(hi). First between block boundaries b * BlockSize (read from the
  // coarse rows), then inside the one block (read from the full rows).
  constexpr size_t B = CdfTable::BlockSize;
  size_t lo = 0, hi = pool_;
  double qLo = 0.0, qHi = 1.0;
  size_t bLo = 0, bHi = (pool_ + B - 1) / B;
  while (bHi - bLo > 1) {
    const size_t b = bLo + (bHi - bLo) / 2;  // 0 < b * B < P
    const double qb = blockCdf(b);
    if (qb <= xi) {
      bLo = b;
      qLo = qb;
    } else {
      bHi = b;
      qHi = qb;
    }
  }
  lo = bLo * B;
  hi = std::min(bHi * B, pool_);
  if (hi - lo > 1) {
    // Inside block bLo each record's F is its value at the block's start until its next step.
    CdfTable::Block blocks[MaxNeighbours];
    for (int i = 0; i < k_; ++i) blocks[i] = table_->block(rows_[i], bLo);
    while (hi - lo > 1) {
      const size_t mid = lo + (hi - lo) / 2;
      const size_t within = mid - bLo * B;
      const double qMid = combine(mid, [&](int i) {
        const CdfTable::Block& k = blocks[i];
        uint32_t f = k.start;
        for (uint32_t n = 0; n < k.count && k.steps[n].index < within; ++n) f = k.steps[n].value;
        return f;
      });
      if (qMid <= xi) {
        lo = mid;
        qLo = qMid;
      } else {
        hi = mid;
        qHi = qMid;
      }
    }
  }
  q = qHi - qLo;
  return lo;
}

}  // namespace cache
}  // namespace lp
