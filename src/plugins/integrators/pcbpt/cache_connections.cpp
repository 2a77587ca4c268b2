#include "cache_connections.h"
#include "pilot.h"
#include "core/bidir/connect.h"
#include "core/scene/scene.h"
#include <algorithm>

namespace lp {
namespace pcbpt {

namespace {
constexpr int ConnectionChunk = 16;
}  // namespace

// The draws of one vertex are made first and their shadow rays, which all end at z_{t-1}, traced
// together as one Embree stream query (in chunks of up to ConnectionChunk); the random numbers
// are those of one connection after the other.
void CacheConnections::connect(const Scene& scene, const bidir::Subpaths& paths, const Point2& raster,
                               Sampler& sampler, bidir::MisPath& mis, bidir::StrategyRecorder& out,
                               PilotWork* work) const {
  const cache::EmitterPool& pool = importanceCache.pool();
  const int maxLength = options.maxLength();
  const double norm = 1.0 / (double(connections) * double(emitterPaths));
  size_t rows[cache::MaxNeighbours];
  double weights[cache::MaxNeighbours];
  struct Draw {
    size_t j;   // pool index
    int times;  // how often this chunk drew it
    bool live;  // a connection with a non-zero value that needs its shadow ray
    const bidir::PathVertex* y;
    int s;
    double q;
    bidir::PendingConnection c;
  };
  Draw draws[ConnectionChunk];
  Ray rays[ConnectionChunk];
  uint8_t blocked[ConnectionChunk];
  // With emitter vertices in the pool (cacheDirect) a draw may make s = 1, a path one segment
  // shorter: the cache's technique of s = 1 must exist wherever next-event estimation does.
  const int shortest = emitterVertices ? 1 : 2;
  for (int t = 2; t <= paths.nz && t + shortest - 1 <= maxLength; ++t) {
    const bidir::PathVertex& C = paths.z[t - 1];
    if (!bidir::canScatterSmoothly(C)) continue;
    const cache::ConnectionMixture q = importanceCache.mixtureAt(C.p(), cache::arrivalNormal(C), rows, weights);
    for (int first = 0; first < connections; first += ConnectionChunk) {
      const int chunk = std::min(ConnectionChunk, connections - first);
      // 48 random bits a draw: the search resolves probabilities far below one float's 2^-24.
      double xi[ConnectionChunk], qs[ConnectionChunk];
      size_t picked[ConnectionChunk];
      for (int k = 0; k < chunk; ++k) xi[k] = double(sampler.next1D()) + double(sampler.next1D()) * 0x1p-24;
      q.sample(xi, chunk, picked, qs);
      // A pool vertex drawn again in the same chunk is the same connection with the same
      // value, visibility and MIS weight (27% of the draws on veach-ajar, 46% on the dining
      // room): made once, it counts as many times as it was drawn.
      int n = 0;
      for (int k = 0; k < chunk; ++k) {
        int seen = 0;
        while (seen < n && draws[seen].j != picked[k]) ++seen;
        if (seen < n) {
          ++draws[seen].times;
          continue;
        }
        Draw& d = draws[n];
        d.j = picked[k];
        d.times = 1;
        d.q = qs[k];
        const cache::PoolVertex& v = pool.vertex(picked[k]);
        d.s = int(v.s);
        d.y = pool.path(v.path);
        d.live = d.s + t - 1 <= maxLength && bidir::prepareConnection(d.y, d.s, paths.z, t, d.c);
        ++n;
      }
      if (work) {
        work->cacheDraws.fetch_add(uint64_t(chunk), std::memory_order_relaxed);
        work->cacheConnections.fetch_add(uint64_t(n), std::memory_order_relaxed);
      }
      int nRays = 0;
      for (int i = 0; i < n; ++i)
        if (draws[i].live) rays[nRays++] = draws[i].c.shadow;
      scene.occluded(rays, size_t(nRays), blocked);
      for (int i = 0, r = 0; i < n; ++i) {
        if (!draws[i].live || blocked[r++]) continue;
        const Draw& d = draws[i];
        bidir::buildMisPath(scene, d.y, d.s, paths.z, t, d.c, mis);
        out.record(d.s, t, d.c.value * float(double(d.times) * norm / d.q), mis, raster, false, true);
      }
    }
  }
}

}  // namespace pcbpt
}  // namespace lp
