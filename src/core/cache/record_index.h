// The importance-cache records' positions in a kd-tree (nanoflann, Blanco and Rai), for the
// k-nearest-record queries of PCBPT (the thesis, sec. 4.2: the 6 spatially closest records).
#pragma once
#include "core/math/vec.h"
#include <memory>
#include <vector>

namespace lp {
namespace cache {

// A record as the queries see it after its distribution is built.
struct CacheRecord {
  Point3 p{0.f};
  Normal3 n{0.f};  // geometric normal at the record (zero: none)
};

class RecordIndex {
 public:
  RecordIndex();
  ~RecordIndex();
  RecordIndex(const RecordIndex&) = delete;
  RecordIndex& operator=(const RecordIndex&) = delete;

  // Replaces the records and rebuilds the tree.
  void build(std::vector<CacheRecord> records);
  size_t size() const { return records_.size(); }
  const CacheRecord& record(size_t i) const { return records_[i]; }
  size_t bytes() const;

  // The (at most) k nearest records to p, closest first: their indices and squared distances.
  // Returns how many were found (min(k, size())). Thread-safe.
  int nearest(const Point3& p, int k, size_t* indices, float* distances2) const;

 private:
  struct Tree;
  std::vector<CacheRecord> records_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace cache
}  // namespace lp
