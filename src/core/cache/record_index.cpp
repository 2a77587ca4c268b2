#include "core/cache/record_index.h"
#include <nanoflann.hpp>

namespace lp {
namespace cache {

namespace {
// nanoflann's dataset interface over the record array.
struct RecordPoints {
  const std::vector<CacheRecord>* records = nullptr;
  size_t kdtree_get_point_count() const { return records->size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return (*records)[i].p[int(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, RecordPoints>, RecordPoints, 3, size_t>;
}  // namespace

struct RecordIndex::Tree {
  RecordPoints points;
  KdTree tree;
  explicit Tree(const std::vector<CacheRecord>& r)
      : points{&r}, tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

RecordIndex::RecordIndex() = default;
RecordIndex::~RecordIndex() = default;

void RecordIndex::build(std::vector<CacheRecord> records) {
  tree_.reset();
  records_ = std::move(records);
  if (!records_.empty()) tree_ = std::make_unique<Tree>(records_);
}

size_t RecordIndex::bytes() const {
  // The tree's nodes are about one per leaf of 10 points plus the index permutation.
  return records_.size() * (sizeof(CacheRecord) + sizeof(size_t)) + (records_.size() / 5 + 1) * 64;
}

int RecordIndex::nearest(const Point3& p, int k, size_t* indices, float* distances2) const {
  if (!tree_ || k <= 0) return 0;
  const float query[3] = {p.x, p.y, p.z};
  return int(tree_->tree.knnSearch(query, size_t(k), indices, distances2));
}

}  // namespace cache
}  // namespace lp
