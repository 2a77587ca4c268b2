#include "core/cache/mixture_sampler.h"
#include <algorithm>
#include <cstdint>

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

void ConnectionMixture::blockValues(const Bracket& br, BlockValues& out) const {
  // Q at every index of the block: what each index adds (the uniform share and every record's
  // rise there, weighted) summed in index order from the block's start, which is Q as the
  // block search saw it. The block's end is also taken from there, and Q is kept below it, so
  // the intervals [Q(j), Q(j + 1)) of all indices tile [0, 1) with no gap or overlap, and the q
  // that searchBlock reports is exactly the probability of what it draws. Up to rounding this
  // is Q of cdf(): the same distribution, summed in another order.
  constexpr size_t B = CdfTable::BlockSize;
  const size_t b = br.lo / B, n = br.hi - br.lo;
  double add[B];
  for (size_t w = 0; w < n; ++w) add[w] = uniformPerIndex_;
  for (int i = 0; i < k_; ++i) {
    const CdfTable::Block blk = table_->block(rows_[i], b);
    for (uint32_t e = 0; e < blk.count; ++e)
      add[CdfTable::stepIndex(blk.steps[e])] += scaledWeights_[i] * double(CdfTable::stepRise(blk.steps[e]));
  }
  out.q[0] = br.qLo;
  for (size_t w = 0; w < n; ++w) out.q[w + 1] = std::min(out.q[w] + add[w], br.qHi);
  out.q[n] = br.qHi;
  out.block = b;
}

size_t ConnectionMixture::searchBlock(double xi, Bracket br, const BlockValues& values, double& q) const {
  if (br.hi - br.lo <= 1) {  // a block of one index (the pool's last): no values needed
    q = br.qHi - br.qLo;
    return br.lo;
  }
  const size_t base = values.block * CdfTable::BlockSize;
  size_t lo = br.lo - base, hi = br.hi - base;  // values.q[lo] <= xi < values.q[hi]
  while (hi - lo > 1) {
    const size_t mid = lo + (hi - lo) / 2;
    if (values.q[mid] <= xi) lo = mid;
    else hi = mid;
  }
  q = values.q[lo + 1] - values.q[lo];
  return base + lo;
}

size_t ConnectionMixture::sample(double xi, double& q) const {
  const Bracket br = findBlock(xi);
  BlockValues values;
  if (br.hi - br.lo > 1) blockValues(br, values);
  return searchBlock(xi, br, values, q);
}

void ConnectionMixture::sample(const double* xi, int n, size_t* index, double* q) const {
  // All blocks first, then the searches inside them in block order: the rows' steps of every
  // draw are fetched from memory at once, and draws that fall in the same block (most of them
  // where the distribution is concentrated) share its values.
  constexpr size_t B = CdfTable::BlockSize;
  Bracket br[MaxBatch];
  int order[MaxBatch];
  BlockValues values;
  for (int first = 0; first < n; first += MaxBatch) {
    const int m = std::min(MaxBatch, n - first);
    for (int d = 0; d < m; ++d) {
      br[d] = findBlock(xi[first + d]);
      prefetchBlock(br[d]);
      int at = d;  // insertion sort by block
      while (at > 0 && br[order[at - 1]].lo > br[d].lo) {
        order[at] = order[at - 1];
        --at;
      }
      order[at] = d;
    }
    values.block = SIZE_MAX;
    for (int o = 0; o < m; ++o) {
      const int d = order[o];
      if (br[d].hi - br[d].lo > 1 && values.block != br[d].lo / B) blockValues(br[d], values);
      index[first + d] = searchBlock(xi[first + d], br[d], values, q[first + d]);
    }
  }
}

}  // namespace cache
}  // namespace lp
