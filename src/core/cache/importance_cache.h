// The importance cache of one PCBPT pass (Popov et al. 2015; the thesis, sec. 4.2, Alg. 4.1):
// M cached emitter subpaths and their pool of connectable vertices (emitter_pool.h), records at
// the vertices t >= 2 of C sensor subpaths from pixels spread evenly over the rendered window,
// and per record a distribution over the pool proportional to the luminance of
//   (pool-vertex throughput) x (its BSDF towards the record) x G x visibility
// [x the record's own BSDF towards the pool vertex, with recordBsdf]. Query points get the
// mixture of their k nearest records' distributions plus a uniform share (mixture_sampler.h).
// Shared code: it knows nothing of any plugin and reads no parameters itself.
#pragma once
#include "core/bidir/walk.h"
#include "core/cache/cdf_table.h"
#include "core/cache/emitter_pool.h"
#include "core/cache/mixture_sampler.h"
#include "core/cache/record_index.h"
#include <string>

namespace lp {

class Scene;
class Sampler;

namespace cache {

// How a query weights its k nearest records (the thesis weights them equally).
enum class Interpolation {
  Equal,     // w_k = 1 / k
  Distance,  // w_k ~ 1 - d_k^2 / (2 d_max^2): nearer records count more, the k-th still half
  Normal,    // w_k ~ max(0, n . n_k), both normals on the side the path arrived from: records
             // on surfaces facing another way (or the back of a thin wall) count less
};
// A vertex's geometric normal turned to the side its incoming direction lies on.
Normal3 arrivalNormal(const bidir::PathVertex& v);
bool parseInterpolation(const std::string& name, Interpolation& out);
const char* interpolationName(Interpolation i);

struct CacheSettings {
  int emitterPaths = 100;     // M
  double cacheRatio = 0.04;   // C = cacheRatio x rendered pixels
  int knn = 6;                // records per query
  double uniformShare = 0.25; // u
  bool recordBsdf = false;    // include the record's BSDF in its distribution
  Interpolation interpolation = Interpolation::Equal;
  bool streamShadowRays = true;  // a record's visibility rays as one Embree stream query
  bool emitterVertices = false;  // the subpaths' y_0 join the pool (emitter_pool.h; pcbpt's cacheDirect)
  bool innerVertices = true;     // their vertices s >= 2 do (false: pcbpt's cacheInner = false)
  // Queries take the knn records of their lookup-grid cell (record_index.h) with about this many
  // cells a record; 0: the kd-tree's own knn search (the thesis).
  double gridCellsPerRecord = 0.0;
  bidir::WalkLimits sensorWalk, emitterWalk;
};

// What one build did, for the statistics block and the EXR header.
struct CacheStats {
  size_t records = 0, poolVertices = 0, bytes = 0;
  uint64_t shadowRays = 0;
  double emitterSeconds = 0, sensorSeconds = 0, cdfSeconds = 0;
};

class ImportanceCache {
 public:
  // Rebuilds the cache for `pass`; every random number comes from `prototype`'s streams keyed
  // by (pass, path index, seed), and each record's distribution depends on that record only,
  // so the cache is the same for any thread count.
  void build(const Scene& scene, const Sampler& prototype, uint32_t pass, const CacheSettings& settings);

  // Forgets the last build (usable() is false until the next).
  void clear();

  // Whether probabilistic connections can be made at all (some record and some pool vertex).
  bool usable() const { return records_.size() > 0 && !pool_.empty(); }
  const EmitterPool& pool() const { return pool_; }
  const CacheStats& stats() const { return stats_; }

  // The connection distribution at query point p (n: its geometric normal on the side the path
  // arrived from, see arrivalNormal): its knn nearest records,
  // weighted as settings.interpolation says, mixed with the uniform share. `rows` and `weights`
  // are the caller's scratch (MaxNeighbours each).
  ConnectionMixture mixtureAt(const Point3& p, const Normal3& n, size_t* rows, double* weights) const;

 private:
  CacheSettings settings_;
  EmitterPool pool_;
  RecordIndex records_;
  CdfTable cdfs_;
  CacheStats stats_;
};

}  // namespace cache
}  // namespace lp
