#include "core/cache/cdf_table.h"
#include <cmath>

namespace lp {
namespace cache {

void CdfTable::reset(size_t rows, size_t poolSize) {
  rows_ = rows;
  pool_ = poolSize;
  cdf_.assign(rows * poolSize, 0);
  coarse_.assign(rows * blocks(), 0);
  empty_.assign(rows, 1);
}

void CdfTable::setRow(size_t r, const float* w) {
  double total = 0.0;
  for (size_t j = 0; j < pool_; ++j)
    if (w[j] > 0.f && std::isfinite(w[j])) total += double(w[j]);
  uint16_t* row = cdf_.data() + r * pool_;
  if (!(total > 0.0) || !std::isfinite(total)) {
    empty_[r] = 1;
    return;
  }
  // Rounded running sums: monotone, and the last entry is exactly Scale.
  double running = 0.0;
  for (size_t j = 0; j < pool_; ++j) {
    if (w[j] > 0.f && std::isfinite(w[j])) running += double(w[j]);
    row[j] = uint16_t(std::lround(std::min(1.0, running / total) * Scale));
  }
  row[pool_ - 1] = uint16_t(Scale);
  uint16_t* coarse = coarse_.data() + r * blocks();
  for (size_t b = 1; b * BlockSize <= pool_; ++b) coarse[b - 1] = row[b * BlockSize - 1];
  empty_[r] = 0;
}


}  // namespace cache
}  // namespace lp
