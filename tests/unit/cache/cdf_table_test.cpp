// The sparse CDF table stores exactly the quantised CDF its definition gives: for every row and
// every index j, F_r(j) * Scale equals the rounded running sum of the row's weights, computed
// here directly as a dense array. Pool sizes below, at and between multiples of the block size,
// rows with many zeros, one weight, and all zeros (empty) are covered.
#include "core/cache/cdf_table.h"
#include "core/math/rng.h"
#include <gtest/gtest.h>
#include <cmath>
#include <vector>

namespace {

using lp::cache::CdfTable;

// The dense definition: entry j is F(j + 1) * Scale.
std::vector<uint32_t> denseCdf(const std::vector<float>& w) {
  double total = 0;
  for (float x : w) total += x > 0.f ? double(x) : 0.0;
  std::vector<uint32_t> f(w.size());
  double running = 0;
  for (size_t j = 0; j < w.size(); ++j) {
    running += w[j] > 0.f ? double(w[j]) : 0.0;
    f[j] = uint32_t(std::lround(std::min(1.0, running / total) * CdfTable::Scale));
  }
  return f;
}

TEST(CdfTable, SparseRowsStoreTheDenseQuantisedCdf) {
  lp::PCG32 rng;
  rng.seed(7, 11);
  for (size_t pool : {1u, 5u, 31u, 32u, 33u, 64u, 100u, 557u}) {
    for (double zeroShare : {0.0, 0.5, 0.95}) {
      const size_t rows = 5;
      CdfTable t;
      t.reset(rows, pool);
      std::vector<std::vector<float>> weights(rows, std::vector<float>(pool, 0.f));
      for (size_t r = 0; r + 1 < rows; ++r)
        for (float& x : weights[r]) x = rng.nextFloat() < zeroShare ? 0.f : std::pow(rng.nextFloat(), 6.f);
      weights[0].assign(pool, 0.f);
      weights[0][pool / 2] = 2.f;  // one weight
      // the last row stays all zero: empty
      for (size_t r = 0; r < rows; ++r) t.setRow(r, weights[r].data());
      t.seal();
      for (size_t r = 0; r < rows; ++r) {
        double total = 0;
        for (float x : weights[r]) total += x;
        if (total == 0) {
          EXPECT_TRUE(t.isEmpty(r));
          continue;
        }
        ASSERT_FALSE(t.isEmpty(r));
        const std::vector<uint32_t> f = denseCdf(weights[r]);
        EXPECT_EQ(t.cdf(r, 0), 0.0);
        EXPECT_EQ(t.cdf(r, pool), 1.0);
        EXPECT_EQ(f[pool - 1], CdfTable::Scale);
        for (size_t j = 1; j < pool; ++j) ASSERT_EQ(t.stored(r, j), f[j - 1]) << "pool " << pool << " row " << r << " j " << j;
        for (size_t b = 1; b * CdfTable::BlockSize < pool; ++b)
          ASSERT_EQ(t.blockStartValue(r, b), f[b * CdfTable::BlockSize - 1]);
      }
    }
  }
}

TEST(CdfTable, AnOccludedMajorityCostsLessThanADenseRow) {
  // 5% of 557 entries non-zero: the row must take well under the 2 bytes per entry of a dense
  // 16-bit row (what the table stored before it was sparse).
  const size_t pool = 557, rows = 50;
  CdfTable t;
  t.reset(rows, pool);
  std::vector<float> w(pool, 0.f);
  for (size_t j = 0; j < pool; j += 20) w[j] = 1.f + float(j);
  for (size_t r = 0; r < rows; ++r) t.setRow(r, w.data());
  t.seal();
  EXPECT_LT(double(t.bytes()) / double(rows * pool), 0.5);
}

}  // namespace
