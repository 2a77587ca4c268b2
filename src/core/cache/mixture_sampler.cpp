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

// The search's state between its two halves: Q(lo) <= xi < Q(hi), lo and hi within one block.
struct ConnectionMixture::Bracket {
  size_t lo, hi;
  double qLo, qHi;
};

ConnectionMixture::Bracket ConnectionMixture::findBlock(double xi) const {
  // Between block boundaries b * BlockSize, from the rows' heads (and the memo).
  constexpr size_t B = CdfTable::BlockSize;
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
  return {bLo * B, std::min(bHi * B, pool_), qLo, qHi};
}

void ConnectionMixture::prefetchBlock(const Bracket& br) const {
  if (br.hi - br.lo <= 1) return;
  for (int i = 0; i < k_; ++i) __builtin_prefetch(table_->block(rows_[i], br.lo / CdfTable::BlockSize).steps);
}

size_t ConnectionMixture::searchBlock(double xi, Bracket br, double& q) const {
  constexpr size_t B = CdfTable::BlockSize;
  if (br.hi - br.lo > 1) {
    // Inside the block each record's F is its value at the block's start until its next step.
    const size_t b = br.lo / B;
    CdfTable::Block blocks[MaxNeighbours];
    for (int i = 0; i < k_; ++i) blocks[i] = table_->block(rows_[i], b);
    while (br.hi - br.lo > 1) {
      const size_t mid = br.lo + (br.hi - br.lo) / 2;
      const size_t within = mid - b * B;
      const double qMid = combine(mid, [&](int i) { return CdfTable::valueAt(blocks[i], within); });
      if (qMid <= xi) {
        br.lo = mid;
        br.qLo = qMid;
      } else {
        br.hi = mid;
        br.qHi = qMid;
      }
    }
  }
  q = br.qHi - br.qLo;
  return br.lo;
}

size_t ConnectionMixture::sample(double xi, double& q) const { return searchBlock(xi, findBlock(xi), q); }

void ConnectionMixture::sample(const double* xi, int n, size_t* index, double* q) const {
  // All blocks first, then the searches inside them: the rows' steps of every draw are fetched
  // from memory at once instead of one draw's after the other's.
  Bracket br[MaxBatch];
  for (int first = 0; first < n; first += MaxBatch) {
    const int m = std::min(MaxBatch, n - first);
    for (int d = 0; d < m; ++d) {
      br[d] = findBlock(xi[first + d]);
      prefetchBlock(br[d]);
    }
    for (int d = 0; d < m; ++d) index[first + d] = searchBlock(xi[first + d], br[d], q[first + d]);
  }
}

}  // namespace cache
}  // namespace lp
