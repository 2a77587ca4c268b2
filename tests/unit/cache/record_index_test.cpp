// The importance cache's kd-tree returns the same k nearest records as a brute-force search.
#include "core/cache/record_index.h"
#include "core/math/rng.h"
#include <gtest/gtest.h>
#include <algorithm>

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

}  // namespace
