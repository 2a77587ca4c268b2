// The lazy interpolated-CDF search of core/cache draws exactly the mixture
// q(j) = (1 - u) sum_k w_k pmf_k(j) + u / P that it reports, for one record, six records,
// records with disjoint supports, empty records and u = 0. Each case is a chi-square test of
// the drawn indices against q(j) computed directly from the rows' weights (independently of the
// CDF search); the suite is shown to reject a sampler that ignores the uniform share.
#include "core/cache/mixture_sampler.h"
#include "core/math/rng.h"
#include <boost/math/distributions/chi_squared.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using lp::cache::CdfTable;
using lp::cache::ConnectionMixture;

constexpr int Tests = 4;  // chi-square tests in this file that must pass, for the Sidak correction
constexpr double Alpha = 0.01;

// q(j) straight from the definition, from the quantised rows' own differences.
std::vector<double> directMixture(const CdfTable& t, const std::vector<size_t>& rows, const std::vector<double>& w,
                                  double u) {
  const size_t P = t.poolSize();
  std::vector<double> q(P, 0.0);
  for (size_t j = 0; j < P; ++j) {
    double mixed = 0.0;
    for (size_t k = 0; k < rows.size(); ++k) mixed += w[k] * (t.cdf(rows[k], j + 1) - t.cdf(rows[k], j));
    q[j] = (rows.empty() ? 0.0 : (1.0 - u) * mixed) + (rows.empty() ? 1.0 : u) / double(P);
  }
  return q;
}

struct Chi2 {
  double pValue = 0;
  int zeroCellHits = 0;
};

// Draws n indices with `draw` and compares the counts with n * expected (cells pooled to >= 5).
template <class Draw>
Chi2 chiSquare(const std::vector<double>& expected, int64_t n, Draw draw) {
  std::vector<int64_t> counts(expected.size(), 0);
  Chi2 r;
  lp::PCG32 rng;
  rng.seed(12345, 678);
  for (int64_t i = 0; i < n; ++i) {
    const size_t j = draw(rng.nextDouble());
    if (expected[j] == 0.0) ++r.zeroCellHits;
    ++counts[j];
  }
  double stat = 0, poolE = 0, poolO = 0;
  int dof = -1;
  for (size_t j = 0; j < expected.size(); ++j) {
    poolE += expected[j] * double(n);
    poolO += double(counts[j]);
    if (poolE >= 5.0) {
      stat += (poolO - poolE) * (poolO - poolE) / poolE;
      ++dof;
      poolE = poolO = 0;
    }
  }
  if (poolE > 0) {
    stat += (poolO - poolE) * (poolO - poolE) / poolE;
    ++dof;
  }
  r.pValue = dof > 0 ? boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof), stat)) : 1.0;
  return r;
}

double sidak() { return 1.0 - std::pow(1.0 - Alpha, 1.0 / Tests); }

// A table of `rows` rows over `pool` vertices with random weights, some zero.
CdfTable randomTable(size_t rows, size_t pool, uint64_t seed, double zeroShare) {
  CdfTable t;
  t.reset(rows, pool);
  lp::PCG32 rng;
  rng.seed(seed, 3);
  std::vector<float> w(pool);
  for (size_t r = 0; r < rows; ++r) {
    for (float& x : w) x = rng.nextFloat() < zeroShare ? 0.f : std::pow(rng.nextFloat(), 4.f) * 10.f;
    t.setRow(r, w.data());
  }
  t.seal();
  return t;
}

void expectSamplesQ(const CdfTable& t, const std::vector<size_t>& rows, const std::vector<double>& w, double u) {
  const ConnectionMixture mix(t, rows.data(), w.data(), int(rows.size()), u);
  const std::vector<double> q = directMixture(t, rows, w, u);
  double sum = 0;
  for (size_t j = 0; j < q.size(); ++j) {
    sum += mix.pmf(j);
    EXPECT_NEAR(mix.pmf(j), q[j], 1e-12) << "index " << j;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(mix.cdf(0), 0.0);
  EXPECT_EQ(mix.cdf(t.poolSize()), 1.0);
  // The reported probability of every draw is the mixture's q(j) of the drawn index.
  int mismatches = 0;
  const Chi2 c = chiSquare(q, 400000, [&](double xi) {
    double qj = -1;
    const size_t j = mix.sample(xi, qj);
    if (std::abs(qj - q[j]) > 1e-12) ++mismatches;
    return j;
  });
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(c.zeroCellHits, 0);
  EXPECT_GE(c.pValue, sidak());
}

TEST(ConnectionMixture, OneRecordSamplesItsOwnDistributionPlusTheUniformShare) {
  const CdfTable t = randomTable(4, 300, 1, 0.5);
  expectSamplesQ(t, {2}, {1.0}, 0.25);
}

TEST(ConnectionMixture, SixRecordsWithUnequalWeights) {
  const CdfTable t = randomTable(20, 257, 2, 0.3);
  expectSamplesQ(t, {3, 7, 11, 0, 19, 5}, {0.3, 0.25, 0.15, 0.12, 0.1, 0.08}, 0.1);
}

TEST(ConnectionMixture, RecordsWithDisjointSupportsAndNoUniformShare) {
  // Record 0 sees only the first half of the pool, record 1 only the second: q must put half
  // of its mass on each, and never draw where both are zero (u = 0).
  CdfTable t;
  t.reset(2, 100);
  std::vector<float> a(100, 0.f), b(100, 0.f);
  for (int j = 0; j < 50; j += 3) a[size_t(j)] = 1.f + float(j);
  for (int j = 50; j < 100; j += 2) b[size_t(j)] = 100.f - float(j);
  t.setRow(0, a.data());
  t.setRow(1, b.data());
  t.seal();
  expectSamplesQ(t, {0, 1}, {0.5, 0.5}, 0.0);
  const ConnectionMixture mix(t, std::vector<size_t>{0, 1}.data(), std::vector<double>{0.5, 0.5}.data(), 2, 0.0);
  double firstHalf = 0;
  for (size_t j = 0; j < 50; ++j) firstHalf += mix.pmf(j);
  EXPECT_NEAR(firstHalf, 0.5, 1e-12);
  EXPECT_EQ(mix.pmf(1), 0.0);  // zero weight in both records, no uniform share
}

TEST(ConnectionMixture, EmptyRecordsAndNoRecordsAreUniform) {
  CdfTable t;
  t.reset(3, 64);
  std::vector<float> zero(64, 0.f);
  t.setRow(1, zero.data());  // saw nothing
  t.seal();
  EXPECT_TRUE(t.isEmpty(1));
  expectSamplesQ(t, {1}, {1.0}, 0.2);
  const ConnectionMixture none(t, nullptr, nullptr, 0, 0.0);
  for (size_t j = 0; j < 64; ++j) EXPECT_NEAR(none.pmf(j), 1.0 / 64, 1e-15);
}

TEST(ConnectionMixture, ASingleVertexPoolIsAlwaysDrawn) {
  CdfTable t;
  t.reset(1, 1);
  const float w = 3.f;
  t.setRow(0, &w);
  t.seal();
  const size_t row = 0;
  const double weight = 1.0;
  const ConnectionMixture mix(t, &row, &weight, 1, 0.25);
  double q = 0;
  EXPECT_EQ(mix.sample(0.999999, q), 0u);
  EXPECT_EQ(q, 1.0);
}

TEST(ConnectionMixture, ManyDrawsAtOnceEqualOneAfterTheOther) {
  // pcbpt draws a vertex's K connections in one call (blocks first, then inside them); every
  // index and q must be those of the single draws, whatever the order of the blocks.
  const CdfTable t = randomTable(8, 557, 5, 0.9);
  const std::vector<size_t> rows{1, 2, 3, 4, 5, 6};
  const std::vector<double> w(6, 1.0 / 6);
  lp::PCG32 rng;
  rng.seed(3, 4);
  for (int round = 0; round < 200; ++round) {
    const int n = 1 + round % 40;  // also more than one batch
    std::vector<double> xi(static_cast<size_t>(n)), qMany(static_cast<size_t>(n));
    std::vector<size_t> many(static_cast<size_t>(n));
    for (double& x : xi) x = rng.nextDouble();
    const ConnectionMixture batch(t, rows.data(), w.data(), 6, 0.25);
    batch.sample(xi.data(), n, many.data(), qMany.data());
    const ConnectionMixture single(t, rows.data(), w.data(), 6, 0.25);
    for (int d = 0; d < n; ++d) {
      double q = 0;
      ASSERT_EQ(single.sample(xi[size_t(d)], q), many[size_t(d)]);
      ASSERT_EQ(q, qMany[size_t(d)]);
    }
  }
}

TEST(ConnectionMixture, TheChiSquareTestRejectsASamplerWithoutTheUniformShare) {
  // Broken variant: draws from the records alone (u = 0) while the estimator would use q with
  // u = 0.3. The test must see it.
  const CdfTable t = randomTable(6, 200, 4, 0.5);
  const std::vector<size_t> rows{0, 1, 2, 3, 4, 5};
  const std::vector<double> w(6, 1.0 / 6);
  const std::vector<double> q = directMixture(t, rows, w, 0.3);
  const ConnectionMixture broken(t, rows.data(), w.data(), 6, 0.0);
  const Chi2 c = chiSquare(q, 400000, [&](double xi) {
    double unused;
    return broken.sample(xi, unused);
  });
  EXPECT_LT(c.pValue, 1e-6);
}

}  // namespace
