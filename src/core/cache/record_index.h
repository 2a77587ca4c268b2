// The importance-cache records' positions in a kd-tree (nanoflann, Blanco and Rai), for the
// k-nearest-record queries of PCBPT (the thesis, sec. 4.2: the 6 spatially closest records).
//
// With a lookup grid (buildGrid) a query instead takes the k records nearest to the centre of
// the grid cell it falls in, found once per cell when the grid is built: a table lookup in
// place of a tree search (which took 11% of a pcbpt pass on veach-ajar, 23% with the cache for
// next-event estimation only on the dining room). Any rule that picks records from the query
// position alone keeps pcbpt unbiased (the mixture's q is evaluated for what it draws); this
// one only changes which records a query mixes, within about a cell of its own nearest.
#pragma once
#include "core/math/vec.h"
#include <cstdint>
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

  // Replaces the records and rebuilds the tree (and no grid).
  void build(std::vector<CacheRecord> records);
  // Builds the lookup grid for queries of k records: about cellsPerRecord cells a record over
  // the records' bounding box (at most MaxGridCells), each with the k records nearest its centre.
  void buildGrid(int k, double cellsPerRecord);
  static constexpr size_t MaxGridCells = size_t(1) << 21;
  static constexpr int MaxGridNeighbours = 32;
  bool hasGrid() const { return !gridRecords_.empty(); }
  // The centre of the grid cell a query at p takes its records from (outside the grid's box:
  // the nearest border cell).
  Point3 gridCellCentre(const Point3& p) const;
  size_t size() const { return records_.size(); }
  const CacheRecord& record(size_t i) const { return records_[i]; }
  size_t bytes() const;

  // The (at most) k nearest records to p, closest first: their indices and squared distances.
  // Returns how many were found (min(k, size())). Thread-safe. With a grid built for k' >= k,
  // the k of its cell (closest to p first); otherwise the tree's.
  int nearest(const Point3& p, int k, size_t* indices, float* distances2) const;

 private:
  struct Tree;
  std::vector<CacheRecord> records_;
  std::unique_ptr<Tree> tree_;
  int treeNearest(const float* query, int k, size_t* indices, float* distances2) const;
  void gridCell(const Point3& p, int* cell) const;
  // The grid: origin, cell size, cells per axis, and per cell gridK_ record indices (fewer
  // records than gridK_: all of them, the rest of the slots unused).
  Point3 gridOrigin_{0.f};
  float cellSize_ = 1.f;
  int dims_[3] = {1, 1, 1};
  int gridK_ = 0, gridFound_ = 0;
  std::vector<uint32_t> gridRecords_;
};

}  // namespace cache
}  // namespace lp
