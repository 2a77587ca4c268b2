#include "core/cache/cdf_table.h"
#include <algorithm>
#include <cmath>

namespace lp {
namespace cache {

void CdfTable::reset(size_t rows, size_t poolSize) {
  rows_ = rows;
  pool_ = poolSize;
  heads_.assign(rows * blocks(), 0);
  rowStart_.assign(rows + 1, 0);
  steps_.clear();
  empty_.assign(rows, 1);
  pending_.assign(rows, {});
}

size_t CdfTable::bytes() const {
  return heads_.size() * sizeof(uint32_t) + rowStart_.size() * sizeof(size_t) + steps_.size() * sizeof(Step) +
         empty_.size();
}

void CdfTable::setRow(size_t r, const float* w) {
  double total = 0.0;
  for (size_t j = 0; j < pool_; ++j)
    if (w[j] > 0.f && std::isfinite(w[j])) total += double(w[j]);
  std::vector<uint64_t>& steps = pending_[r];
  steps.clear();
  if (!(total > 0.0) || !std::isfinite(total)) {
    empty_[r] = 1;
    return;
  }
  // Rounded running sums: monotone, and the last is exactly Scale (the running sum adds the same
  // doubles in the same order as the total). Only where the rounded value changes is kept.
  double running = 0.0;
  uint32_t previous = 0;
  for (size_t j = 0; j < pool_; ++j) {
    if (!(w[j] > 0.f && std::isfinite(w[j]))) continue;
    running += double(w[j]);
    const uint32_t f = j + 1 == pool_ ? Scale : uint32_t(std::lround(std::min(1.0, running / total) * Scale));
    if (f != previous) steps.push_back(uint64_t(j) << 16 | f);
    previous = f;
  }
  empty_[r] = 0;
}

void CdfTable::seal() {
  // Each step becomes ceil(rise / MaxRise) entries at its index.
  auto entries = [](const std::vector<uint64_t>& steps) {
    size_t n = 0;
    uint32_t previous = 0;
    for (uint64_t st : steps) {
      const uint32_t f = uint32_t(st & 0xFFFFu);
      n += (f - previous + MaxRise - 1) / MaxRise;
      previous = f;
    }
    return n;
  };
  size_t total = 0;
  for (size_t r = 0; r < rows_; ++r) {
    const size_t n = entries(pending_[r]);
    if (n > 0xFFFFu) {  // more entries than a head can point past: uniform instead
      pending_[r].clear();
      empty_[r] = 1;
    } else {
      total += n;
    }
  }
  steps_.resize(total);
  const size_t B = blocks();
  size_t at = 0;
  for (size_t r = 0; r < rows_; ++r) {
    rowStart_[r] = at;
    uint32_t* heads = heads_.data() + r * B;
    const std::vector<uint64_t>& steps = pending_[r];
    uint32_t f = 0;
    size_t i = 0;
    for (size_t b = 0; b < B; ++b) {
      heads[b] = uint32_t(at - rowStart_[r]) << 16 | f;
      for (; i < steps.size() && (steps[i] >> 16) < (b + 1) * BlockSize; ++i) {
        const uint32_t index = uint32_t((steps[i] >> 16) % BlockSize), next = uint32_t(steps[i] & 0xFFFFu);
        for (uint32_t rise = next - f; rise > 0;) {
          const uint32_t part = std::min(rise, MaxRise);
          steps_[at++] = Step(index << 11 | part);
          rise -= part;
        }
        f = next;
      }
    }
  }
  rowStart_[rows_] = at;
  pending_.clear();
  pending_.shrink_to_fit();
}

}  // namespace cache
}  // namespace lp
