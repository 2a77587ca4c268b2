// pcbpt's probabilistic connections (the thesis's Algorithm 4.2): K connections at every sensor
// vertex z_{t-1}, t >= 2, to cached emitter vertices drawn from the importance cache's mixture
// q at that vertex, each adding w * f / (K * M * q(j) * p) (thesis, eq. 3.4). With emitter
// vertices in the pool a draw of y_0 is the cache's own technique of s = 1 (cacheDirect,
// StrategyCounts), with the same estimator.
#pragma once
#include "core/bidir/strategies.h"
#include "core/cache/importance_cache.h"

namespace lp {
namespace pcbpt {

struct PilotWork;

struct CacheConnections {
  const cache::ImportanceCache& importanceCache;
  const bidir::BidirOptions& options;
  int connections = 10;   // K
  int emitterPaths = 100; // M
  bool emitterVertices = false;  // the pool holds y_0 too (cacheDirect): draws may make s = 1

  // The connections of one pixel sample's sensor subpath, each handed to `out` as strategy
  // (s, t). `work`, when given, counts the draws and the distinct connections (pilot.h).
  void connect(const Scene& scene, const bidir::Subpaths& paths, const Point2& raster, Sampler& sampler,
               bidir::MisPath& mis, bidir::StrategyRecorder& out, PilotWork* work = nullptr) const;
};

}  // namespace pcbpt
}  // namespace lp
