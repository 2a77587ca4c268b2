// One discrete distribution per importance-cache record over the same pool of cached emitter
// vertices, stored as a quantised cumulative distribution in one contiguous array (the thesis,
// sec. 4.2: "we save the PMFs in contiguous memory"). The quantisation to 16 bits only changes
// which distribution is sampled, never the estimator's correctness: the sampler evaluates the
// same quantised values it searches (mixture_sampler.h), so q(j) is exact for what was drawn.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lp {
namespace cache {

class CdfTable {
 public:
  // Rows of `poolSize` entries each; every row starts out empty (see isEmpty).
  void reset(size_t rows, size_t poolSize);
  size_t rows() const { return rows_; }
  size_t poolSize() const { return pool_; }
  size_t bytes() const { return (cdf_.size() + coarse_.size()) * sizeof(uint16_t) + empty_.size(); }

  // Fills row r from non-negative weights (poolSize of them); a row whose weights are all zero
  // (or not finite) stays empty. Thread-safe for distinct rows.
  void setRow(size_t r, const float* weights);

  // An empty row stands for the uniform distribution (its record saw no pool vertex).
  bool isEmpty(size_t r) const { return empty_[r] != 0; }
  // F_r(j) = P(index < j) for j = 0 .. poolSize, in [0, 1]: F_r(0) = 0, F_r(poolSize) = 1.
  double cdf(size_t r, size_t j) const {
    if (j == 0) return 0.0;
    if (j >= pool_) return 1.0;
    if (empty_[r]) return double(j) / double(pool_);
    return double(cdf_[r * pool_ + j - 1]) * (1.0 / Scale);
  }
  // Row r's stored values: entry j - 1 is F_r(j) * Scale (non-empty rows only).
  const uint16_t* row(size_t r) const { return cdf_.data() + r * pool_; }
  // Every BlockSize-th of them, contiguous (entry b - 1 is F_r(b * BlockSize)): a search first
  // finds the block in this short array, then the index inside one block of row(), so each
  // draw touches two cache lines per record instead of one per bisection step.
  static constexpr size_t BlockSize = 32;
  size_t blocks() const { return (pool_ + BlockSize - 1) / BlockSize; }
  const uint16_t* coarseRow(size_t r) const { return coarse_.data() + r * blocks(); }

  static constexpr uint32_t Scale = 65535;  // F = stored / Scale

 private:
  size_t rows_ = 0, pool_ = 0;
  std::vector<uint16_t> cdf_;  // row r holds F_r(1) .. F_r(poolSize) (F_r(poolSize) = Scale)
  std::vector<uint16_t> coarse_;  // row r holds F_r(BlockSize), F_r(2 BlockSize), ...
  std::vector<uint8_t> empty_;
};

}  // namespace cache
}  // namespace lp
