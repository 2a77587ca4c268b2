#include "core/cache/record_index.h"
#include <nanoflann.hpp>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>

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
  gridRecords_.clear();
  gridK_ = gridFound_ = 0;
  records_ = std::move(records);
  if (!records_.empty()) tree_ = std::make_unique<Tree>(records_);
}

void RecordIndex::buildGrid(int k, double cellsPerRecord) {
  gridRecords_.clear();
  gridK_ = gridFound_ = 0;
  if (!tree_ || k <= 0) return;
  Point3 lo = records_[0].p, hi = records_[0].p;
  for (const CacheRecord& r : records_) {
    lo = glm::min(lo, r.p);
    hi = glm::max(hi, r.p);
  }
  const Vec3 extent = hi - lo;
  if (!(std::isfinite(extent.x) && std::isfinite(extent.y) && std::isfinite(extent.z))) return;  // the tree serves
  const double longest = std::max(1e-6, double(std::max(extent.x, std::max(extent.y, extent.z))));
  // Cubic cells, as many as asked for over the box (each side padded by a thousandth of the
  // longest so that flat record sets still get a volume), never more than MaxGridCells.
  const double pad = 1e-3 * longest;
  const double volume = (extent.x + pad) * (extent.y + pad) * (extent.z + pad);
  const double target = std::min(double(MaxGridCells), std::max(1.0, cellsPerRecord * double(records_.size())));
  double h = std::max(std::cbrt(volume / target), longest / 1024.0);
  auto cells = [&](double side, int* d) {
    double n = 1.0;
    for (int a = 0; a < 3; ++a) {
      d[a] = std::max(1, int(std::ceil((double(extent[a]) + pad) / side)));
      n *= double(d[a]);
    }
    return n;
  };
  while (cells(h, dims_) > double(MaxGridCells)) h *= 1.25;
  cellSize_ = float(h);
  gridOrigin_ = lo - Vec3(float(0.5 * pad));
  gridK_ = std::min(k, MaxGridNeighbours);
  const size_t total = size_t(dims_[0]) * size_t(dims_[1]) * size_t(dims_[2]);
  gridRecords_.assign(total * size_t(gridK_), 0u);
  gridFound_ = int(std::min<size_t>(size_t(gridK_), records_.size()));
  tbb::parallel_for(size_t(0), total, [&](size_t c) {
    const size_t x = c % size_t(dims_[0]), y = (c / size_t(dims_[0])) % size_t(dims_[1]),
                 z = c / (size_t(dims_[0]) * size_t(dims_[1]));
    const Point3 centre = gridOrigin_ + cellSize_ * Vec3(float(x) + 0.5f, float(y) + 0.5f, float(z) + 0.5f);
    const float query[3] = {centre.x, centre.y, centre.z};
    size_t idx[MaxGridNeighbours];
    float d2[MaxGridNeighbours];
    const int found = treeNearest(query, gridK_, idx, d2);
    for (int i = 0; i < found; ++i) gridRecords_[c * size_t(gridK_) + size_t(i)] = uint32_t(idx[i]);
  });
}

size_t RecordIndex::bytes() const {
  // The tree's nodes are about one per leaf of 10 points plus the index permutation.
  return records_.size() * (sizeof(CacheRecord) + sizeof(size_t)) + (records_.size() / 5 + 1) * 64 +
         gridRecords_.size() * sizeof(uint32_t);
}

void RecordIndex::gridCell(const Point3& p, int* cell) const {
  for (int a = 0; a < 3; ++a) {
    const float f = std::floor((p[a] - gridOrigin_[a]) / cellSize_);
    cell[a] = f >= 0.f ? std::min(dims_[a] - 1, int(std::min(f, 1e9f))) : 0;  // outside the box: its border cell
  }
}

Point3 RecordIndex::gridCellCentre(const Point3& p) const {
  int cell[3];
  gridCell(p, cell);
  return gridOrigin_ + cellSize_ * Vec3(float(cell[0]) + 0.5f, float(cell[1]) + 0.5f, float(cell[2]) + 0.5f);
}

int RecordIndex::treeNearest(const float* query, int k, size_t* indices, float* distances2) const {
  return int(tree_->tree.knnSearch(query, size_t(k), indices, distances2));
}

int RecordIndex::nearest(const Point3& p, int k, size_t* indices, float* distances2) const {
  if (!tree_ || k <= 0) return 0;
  if (gridRecords_.empty() || k > gridK_) {
    const float query[3] = {p.x, p.y, p.z};
    return treeNearest(query, k, indices, distances2);
  }
  int cell[3];
  gridCell(p, cell);
  const size_t c = (size_t(cell[2]) * size_t(dims_[1]) + size_t(cell[1])) * size_t(dims_[0]) + size_t(cell[0]);
  const int n = std::min(k, gridFound_);
  // The cell's records in their order by distance to p (insertion sort: n is at most 32).
  for (int i = 0; i < n; ++i) {
    const size_t r = gridRecords_[c * size_t(gridK_) + size_t(i)];
    const Vec3 d = records_[r].p - p;
    const float dd = glm::dot(d, d);
    int j = i;
    while (j > 0 && (distances2[j - 1] > dd || (distances2[j - 1] == dd && indices[j - 1] > r))) {
      distances2[j] = distances2[j - 1];
      indices[j] = indices[j - 1];
      --j;
    }
    distances2[j] = dd;
    indices[j] = r;
  }
  return n;
}

}  // namespace cache
}  // namespace lp
