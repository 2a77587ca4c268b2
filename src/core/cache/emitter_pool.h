// The M emitter subpaths that one PCBPT pass caches, and the pool of their vertices that a
// probabilistic connection may end at: y_{s-1} with s >= 2 (s = 0 and 1 belong to the ordinary
// strategies), a surface that scatters through a smooth lobe (a delta lobe cannot be joined)
// and a non-black throughput (thesis, sec. 4.2: leaving the rest out cut memory to a third).
// With `emitterVertices` (pcbpt's cacheDirect) the subpaths' y_0 join too, where the cache can
// join their emitter (cacheCanJoinEmitter: points on surface emitters, directions of emitters
// at infinity), so that the records' rows also rank emitter points and directions, as
// importance caching does for next-event estimation (Georgiev et al., "Importance Caching for
// Complex Illumination", Eurographics 2012).
// The whole subpath is kept because the MIS weights need every vertex's densities.
#pragma once
#include "core/bidir/vertex.h"
#include <cstdint>
#include <vector>

namespace lp {
namespace cache {

// Pool vertex: y_{s-1} of cached subpath `path`.
struct PoolVertex {
  uint32_t path = 0;
  uint32_t s = 0;
};

class EmitterPool {
 public:
  // Room for `paths` subpaths; each is filled by setPath (thread-safe for distinct paths).
  void reset(size_t paths);
  void setPath(size_t m, const bidir::PathVertex* vertices, int count);
  // Lists the connectable vertices of all subpaths, in (path, s) order.
  // `innerVertices` false: only the y_0 (pcbpt's cacheInner = false).
  void collect(bool emitterVertices = false, bool innerVertices = true);

  size_t paths() const { return paths_.size(); }
  size_t size() const { return pool_.size(); }
  bool empty() const { return pool_.empty(); }
  const PoolVertex& vertex(size_t j) const { return pool_[j]; }
  const bidir::PathVertex* path(size_t m) const { return paths_[m].data(); }
  const bidir::PathVertex& end(size_t j) const { return paths_[pool_[j].path][pool_[j].s - 1]; }
  size_t bytes() const;

 private:
  std::vector<std::vector<bidir::PathVertex>> paths_;
  std::vector<PoolVertex> pool_;
};

}  // namespace cache
}  // namespace lp
