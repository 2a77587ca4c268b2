// Sampling the interpolated connection distribution of PCBPT (Popov et al., "Probabilistic
// Connections for Bidirectional Path Tracing", EGSR 2015; the thesis, sec. 4.2 and Alg. 4.2):
//   q(j) = (1 - u) * sum_k w_k pmf_k(j) + u / P
// over a pool of P cached emitter vertices, where pmf_k is the distribution of the k-th nearest
// importance-cache record and u the defensive uniform share. The uniform share is what keeps
// the estimator unbiased: a pool vertex that the query point sees but every nearby record saw as
// occluded would otherwise have q(j) = 0 and its contribution would be lost (PCBPT notes).
// Sampling inverts the mixture's CDF Q(j) = (1 - u) sum_k w_k F_k(j) + u j / P by a binary
// search that evaluates the k CDFs only where it probes ("lazy" search, thesis sec. 4.2): at
// block boundaries (every 32 indices) from the rows' heads, then inside the one block reached
// from the k rows' entries there. No array over the pool is built per query. The draw's
// q(j) = Q(j + 1) - Q(j) is taken from the same search's values, so the probability used in the
// estimator is exactly that of the draw; pmf(j) gives the same q up to rounding.
#pragma once
#include "core/cache/cdf_table.h"
#include <cstddef>

namespace lp {
namespace cache {

constexpr int MaxNeighbours = 32;

class ConnectionMixture {
 public:
  // `rows`: the k records' rows of `table`; `weights`: their interpolation weights (summing to
  // one; copied); `uniformShare` in [0, 1]. k = 0 gives the uniform distribution.
  ConnectionMixture(const CdfTable& table, const size_t* rows, const double* weights, int k, double uniformShare);

  // The index j with Q(j) <= xi < Q(j + 1), for xi in [0, 1); `q` receives q(j).
  size_t sample(double xi, double& q) const;
  // The same for n draws at once (index[d] and q[d] for xi[d]): the same results as n calls.
  void sample(const double* xi, int n, size_t* index, double* q) const;
  // q(j) of any pool index.
  double pmf(size_t j) const { return cdf(j + 1) - cdf(j); }
  // Q(j), j = 0 .. P: Q(0) = 0, Q(P) = 1 exactly.
  double cdf(size_t j) const {
    if (j == 0) return 0.0;
    if (j >= pool_) return 1.0;
    return combine(j, [&](int i) { return table_->stored(rows_[i], j); });
  }

 private:
  // Q(j) from the records' stored values at j. The block search and the fine search both come
  // here, so a block boundary's Q is the same double whichever array it was read from.
  template <class Stored>
  double combine(size_t j, Stored stored) const {
    double q = uniformPerIndex_ * double(j);
    for (int i = 0; i < k_; ++i) q += scaledWeights_[i] * double(stored(i));
    return q;
  }

  // The non-empty records' rows with (1 - u) w_k / Scale; the uniform share and the weights of
  // empty records (which stand for the uniform distribution) folded into one term per index.
  // Q at the block boundaries that a draw probed, kept for the next draws from the same mixture
  // (pcbpt makes K of them per query point, and the first bisection steps are the same for all):
  // still evaluated lazily, only where probed, and the same doubles as without the memo.
  static constexpr size_t MemoBlocks = 256;
  mutable double blockQ_[MemoBlocks];
  mutable uint64_t blockKnown_[MemoBlocks / 64] = {};
  double blockCdf(size_t b) const;
  struct Bracket;
  Bracket findBlock(double xi) const;
  void prefetchBlock(const Bracket& br) const;
  struct BlockValues {
    size_t block;                           // which block q describes
    double q[CdfTable::BlockSize + 1];      // Q at each index of the block and at its end
  };
  void blockValues(const Bracket& br, BlockValues& out) const;
  size_t searchBlock(double xi, Bracket br, const BlockValues& values, double& q) const;
  static constexpr int MaxBatch = 16;

  const CdfTable* table_;
  size_t rows_[MaxNeighbours];
  double scaledWeights_[MaxNeighbours];
  int k_ = 0;
  double uniformPerIndex_ = 0.0;
  size_t pool_;
};

}  // namespace cache
}  // namespace lp
