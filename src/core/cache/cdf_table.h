// One discrete distribution per importance-cache record over the same pool of cached emitter
// vertices, stored as a quantised cumulative distribution in contiguous memory (the thesis,
// sec. 4.2: "we save the PMFs in contiguous memory"). The quantisation to 16 bits only changes
// which distribution is sampled, never the estimator's correctness: the sampler evaluates the
// same quantised values it searches (mixture_sampler.h), so q(j) is exact for what was drawn.
//
// Sparse rows: most of a record's pool vertices are occluded from it or face away (8% of the
// entries are non-zero on veach-ajar, 4% on the White Room with the blinds down, 13-49% on the
// other shared scenes), so a row keeps only the indices where its quantised CDF steps, each as
// 16 bits: its index within its block and how much F rises there (a rise above 2047 / 65535 of
// the row is split into several entries at the same index; at most 32 such in a row, since the
// rises add up to 65535): 2 bytes per step instead of 2 bytes per pool vertex.
// Per block of BlockSize indices one 32-bit head holds F at the block's start and where the
// block's steps begin (relative to the row's first step), so a search reads the heads for the
// block and one short run of steps inside it. F_r(j) is the same 16-bit integer as in a dense
// row, so the sampler's arithmetic, and every image, is what a dense table gives. A row with
// more than 65535 entries (only possible in a pool of more vertices) is kept as empty, i.e. as the
// uniform distribution: a worse distribution for that record, never a wrong q.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lp {
namespace cache {

class CdfTable {
 public:
  static constexpr uint32_t Scale = 65535;  // F = stored / Scale
  static constexpr size_t BlockSize = 32;

  // Rows of `poolSize` entries each; every row starts out empty (see isEmpty).
  void reset(size_t rows, size_t poolSize);
  size_t rows() const { return rows_; }
  size_t poolSize() const { return pool_; }
  size_t blocks() const { return (pool_ + BlockSize - 1) / BlockSize; }
  size_t bytes() const;

  // Fills row r from non-negative weights (poolSize of them); a row whose weights are all zero
  // (or not finite) stays empty. Thread-safe for distinct rows. seal() must follow the last one
  // before anything is read.
  void setRow(size_t r, const float* weights);
  // Packs the rows set since reset into the contiguous arrays the readers use.
  void seal();

  // An empty row stands for the uniform distribution (its record saw no pool vertex).
  bool isEmpty(size_t r) const { return empty_[r] != 0; }
  // F_r(j) = P(index < j) for j = 0 .. poolSize, in [0, 1]: F_r(0) = 0, F_r(poolSize) = 1.
  double cdf(size_t r, size_t j) const {
    if (j == 0) return 0.0;
    if (j >= pool_) return 1.0;
    if (empty_[r]) return double(j) / double(pool_);
    return double(stored(r, j)) * (1.0 / Scale);
  }
  // F_r(j) * Scale as stored, for 0 < j < poolSize (non-empty rows only).
  uint32_t stored(size_t r, size_t j) const {
    return valueAt(block(r, j / BlockSize), j % BlockSize);
  }

  // One entry of a row: F rises by rise / Scale at index b * BlockSize + index of its block b.
  using Step = uint16_t;
  static constexpr uint32_t MaxRise = (1u << 11) - 1;
  static uint32_t stepIndex(Step s) { return uint32_t(s) >> 11; }
  static uint32_t stepRise(Step s) { return uint32_t(s) & MaxRise; }
  // Block b of row r: F at its start (F_r(b * BlockSize) * Scale) and its entries in index
  // order; F_r(b * BlockSize + i) * Scale is the start plus the rises of the entries with index < i.
  struct Block {
    uint32_t start;
    const Step* steps;
    uint32_t count;
  };
  // F_r(b * BlockSize + within) * Scale from block b's start and entries, within < BlockSize.
  static uint32_t valueAt(const Block& k, size_t within) {
    uint32_t f = k.start;
    for (uint32_t i = 0; i < k.count && stepIndex(k.steps[i]) < within; ++i) f += stepRise(k.steps[i]);
    return f;
  }
  // F_r(b * BlockSize) * Scale, b = 0 .. blocks() - 1, from the row's heads.
  uint32_t blockStartValue(size_t r, size_t b) const { return heads_[r * blocks() + b] & 0xFFFFu; }
  Block block(size_t r, size_t b) const {
    const uint32_t* h = heads_.data() + r * blocks();
    const Step* first = steps_.data() + rowStart_[r];
    const uint32_t begin = h[b] >> 16, end = b + 1 < blocks() ? h[b + 1] >> 16 : uint32_t(rowStart_[r + 1] - rowStart_[r]);
    return {h[b] & 0xFFFFu, first + begin, end - begin};
  }

 private:
  size_t rows_ = 0, pool_ = 0;
  std::vector<uint32_t> heads_;    // row r, block b: (first step - row's first step) << 16 | F at b's start
  std::vector<size_t> rowStart_;   // row r's first step; rows() + 1 of them
  std::vector<Step> steps_;
  std::vector<uint8_t> empty_;
  std::vector<std::vector<uint64_t>> pending_;  // setRow's steps (pool index << 16 | value) until seal
};

}  // namespace cache
}  // namespace lp
