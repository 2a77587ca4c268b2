// The importance cache's kd-tree returns the same k nearest records as a brute-force search;
// its lookup grid returns the k nearest records of the query's cell centre, closest to the
// query first.
#include "core/cache/record_index.h"
#include "core/math/rng.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <vector>

namespace {

using lp::cache::CacheRecord;
using lp::cache::RecordIndex;

TEST(RecordIndex, NearestRecordsEqualABruteForceSearch) {
  lp::PCG32 rng;
  std::vector<CacheRecord> records(2000);
  for (CacheRecord& r : records) r.p = lp::Point3(rng.nextFloat(), rng.nextFloat() * 3.f, rng.nextFloat() - 5.f);
  const std::vector<CacheRecord> copy = records;
  RecordIndex index;
  index.build(records);
  ASSERT_EQ(index.size(), 2000u);
  for (int q = 0; q < 200; ++q) {
    const lp::Point3 p(rng.nextFloat() * 1.2f - 0.1f, rng.nextFloat() * 3.f, rng.nextFloat() - 5.f);
    size_t idx[6];
    float d2[6];
    ASSERT_EQ(index.nearest(p, 6, idx, d2), 6);
    std::vector<std::pair<float, size_t>> all;
    for (size_t i = 0; i < copy.size(); ++i) {
      const lp::Vec3 d = copy[i].p - p;
      all.emplace_back(glm::dot(d, d), i);
    }
    std::sort(all.begin(), all.end());
    for (int k = 0; k < 6; ++k) {
      EXPECT_FLOAT_EQ(d2[k], all[size_t(k)].first) << "query " << q << " neighbour " << k;
      EXPECT_EQ(index.record(idx[k]).p, copy[all[size_t(k)].second].p);
    }
  }
}

TEST(RecordIndex, FewerRecordsThanAskedForAndNone) {
  RecordIndex index;
  size_t idx[6];
  float d2[6];
  EXPECT_EQ(index.nearest(lp::Point3(0.f), 6, idx, d2), 0);
  index.build({CacheRecord{lp::Point3(1.f), lp::Normal3(0.f)}, CacheRecord{lp::Point3(2.f), lp::Normal3(0.f)}});
  EXPECT_EQ(index.nearest(lp::Point3(0.f), 6, idx, d2), 2);
  EXPECT_EQ(index.record(idx[0]).p, lp::Point3(1.f));
}

// The brute-force k nearest of p: (squared distance, index), closest first.
std::vector<std::pair<float, size_t>> bruteNearest(const std::vector<CacheRecord>& records, const lp::Point3& p, int k) {
  std::vector<std::pair<float, size_t>> all;
  for (size_t i = 0; i < records.size(); ++i) {
    const lp::Vec3 d = records[i].p - p;
    all.emplace_back(glm::dot(d, d), i);
  }
  std::sort(all.begin(), all.end());
  all.resize(std::min(all.size(), size_t(k)));
  return all;
}

TEST(RecordIndex, TheGridGivesTheRecordsNearestTheQuerysCellCentreClosestToTheQueryFirst) {
  lp::PCG32 rng;
  std::vector<CacheRecord> records(3000);
  for (CacheRecord& r : records) r.p = lp::Point3(rng.nextFloat() * 4.f, rng.nextFloat(), rng.nextFloat() * 2.f);
  RecordIndex index;
  index.build(records);
  index.buildGrid(6, 8.0);
  ASSERT_TRUE(index.hasGrid());
  long shared = 0, insideQueries = 0;
  for (int q = 0; q < 500; ++q) {
    // Some queries outside the records' box: they take its border cells.
    const lp::Point3 p(rng.nextFloat() * 4.4f - 0.2f, rng.nextFloat() * 1.2f - 0.1f, rng.nextFloat() * 2.f);
    size_t idx[6];
    float d2[6];
    ASSERT_EQ(index.nearest(p, 6, idx, d2), 6);
    const lp::Point3 centre = index.gridCellCentre(p);
    const auto expected = bruteNearest(records, centre, 6);
    std::vector<size_t> got(idx, idx + 6), want;
    for (const auto& e : expected) want.push_back(e.second);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want) << "query " << q;
    for (int k = 0; k < 6; ++k) {
      const lp::Vec3 d = records[idx[k]].p - p;
      EXPECT_FLOAT_EQ(d2[k], glm::dot(d, d));
      if (k > 0) EXPECT_LE(d2[k - 1], d2[k]);
    }
    // How many of the query's own nearest six it gets (inside the box: outside, its border
    // cell's centre can lie far from it).
    const bool inside = p.x >= 0.f && p.x <= 4.f && p.y >= 0.f && p.y <= 1.f;
    if (inside) {
      std::vector<size_t> own;
      for (const auto& e : bruteNearest(records, p, 6)) own.push_back(e.second);
      for (size_t r : own) shared += std::count(got.begin(), got.end(), r);
      ++insideQueries;
    }
  }
  // A cell holds about 1/8 of a record: a query shares most of its own nearest six.
  ASSERT_GT(insideQueries, 300);
  EXPECT_GT(double(shared) / double(insideQueries), 4.5) << shared << " of " << 6 * insideQueries;
  // More neighbours than the grid holds: the tree's own search.
  size_t idx[8];
  float d2[8];
  const lp::Point3 p(1.f, 0.5f, 1.f);
  ASSERT_EQ(index.nearest(p, 8, idx, d2), 8);
  const auto own = bruteNearest(records, p, 8);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(idx[k], own[size_t(k)].second);
}

TEST(RecordIndex, TheGridOfAFlatRecordSetAndOfFewRecords) {
  std::vector<CacheRecord> flat;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 100; ++j) flat.push_back(CacheRecord{lp::Point3(float(i), 0.f, float(j)), lp::Normal3(0.f)});
  RecordIndex index;
  index.build(flat);
  index.buildGrid(6, 8.0);
  ASSERT_TRUE(index.hasGrid());
  size_t idx[6];
  float d2[6];
  ASSERT_EQ(index.nearest(lp::Point3(50.2f, 3.f, 50.2f), 6, idx, d2), 6);
  EXPECT_EQ(flat[idx[0]].p, lp::Point3(50.f, 0.f, 50.f));
  RecordIndex two;
  two.build({CacheRecord{lp::Point3(1.f), lp::Normal3(0.f)}, CacheRecord{lp::Point3(2.f), lp::Normal3(0.f)}});
  two.buildGrid(6, 8.0);
  EXPECT_EQ(two.nearest(lp::Point3(0.f), 6, idx, d2), 2);
  EXPECT_EQ(two.record(idx[0]).p, lp::Point3(1.f));
}

}  // namespace
