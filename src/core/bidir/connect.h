// The strategies (s, t) of bidirectional path tracing (Veach's thesis, ch. 10): s vertices
// y_0 .. y_{s-1} of the emitter subpath joined to t vertices z_0 .. z_{t-1} of the sensor
// subpath. Each function returns the unweighted contribution f(x) / p_{s,t}(x) (visibility
// included) and fills the MIS view of the full path (mis.h), so that any heuristic and any
// per-strategy sample counts can weigh it. Strategies that cannot produce a path (delta ends,
// black BSDF values) return black before any ray is traced.
#pragma once
#include "core/bidir/mis.h"
#include "core/bidir/vertex.h"
#include "core/bsdf/bsdf.h"
#include "core/sampler/sampler.h"

namespace lp {

class Scene;

namespace bidir {

// Whether a connection may end at walk vertex v: a surface that scatters through a smooth lobe
// (a delta lobe cannot be joined deterministically).
inline bool canScatterSmoothly(const PathVertex& v) {
  return v.kind == VertexKind::Surface && v.bsdf && v.bsdf->hasSmoothLobe();
}

// Room for the MIS view of one full path. Every function below that returns a non-black
// sample has filled it for that sample's path.
struct MisPath {
  MisVertex* vertices = nullptr;  // capacity: at least s + t
  int n = 0;
  // When set, receives the vertex the connection made itself (y_0 of next-event estimation,
  // z_0 of a sensor connection): the density test (tests/unit/bidir) rebuilds the full path
  // from it. The integrators leave it null.
  PathVertex* madeVertex = nullptr;
  // The emitter that x_0 lies on (the per-strategy counts depend on whether pcbpt's cache can
  // join it, StrategyCounts).
  const Emitter* firstEmitter = nullptr;
};

// Whether pcbpt's cache can hold y_0 of emitter e as a pool vertex and join it (cacheDirect):
// a point on a surface emitter, or a direction of an emitter at infinity that is not a delta.
inline bool cacheCanJoinEmitter(const Emitter* e) {
  return e && (e->isOnSurface() || (e->isInfinite() && !e->isDelta()));
}

// s = 0: z_{t-1} lies on an area emitter (emitter = its emitter) or is an Environment vertex
// (emitter = one of the emitters at infinity). t >= 2.
Spectrum connectEmitterHit(const Scene& scene, const PathVertex* z, int t, const Emitter& emitter, MisPath& mis);

// s = 1 by next-event estimation: samples an emitter (or takes `chosen`, picked elsewhere with
// the scene's selection pmf, e.g. by the emitter walk) and a point on it for z_{t-1} (t >= 2).
// `skipJoinable`: make no sample (after the same random numbers) when the emitter is one pcbpt's
// cache joins (cacheCanJoinEmitter), whose s = 1 the cache then makes alone (plainDirect = false).
Spectrum connectDirect(const Scene& scene, const PathVertex* z, int t, Sampler& sampler, MisPath& mis,
                       const Emitter* chosen = nullptr, bool skipJoinable = false);

// t = 1: y_{s-1} connected to the sensor (s >= 1). `raster` receives the film position.
Spectrum connectSensor(const Scene& scene, const PathVertex* y, int s, Sampler& sampler, Point2& raster,
                       MisPath& mis);


// s >= 1, t >= 2 through the two subpaths' own end vertices (for s = 1: y_0 on a surface emitter,
// or, as pcbpt's cache joins it, y_0 of an emitter at infinity: a direction).
Spectrum connectVertices(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t, MisPath& mis);

// connectVertices in two halves, for a caller that traces the visibility of many connections
// together (pcbpt's K connections at one sensor vertex, as one Embree stream query): the
// unoccluded contribution and its shadow ray, or false when the strategy gives black without a
// ray. A visible connection's MIS view then comes from buildMisPath(scene, y, s, z, t, nullptr).
struct PendingConnection {
  Spectrum value{0.f};
  Ray shadow;
  // The unit direction from y_{s-1} to z_{t-1} and its local forms at the two ends (woL only
  // when y_{s-1} is a surface), which buildMisPath would otherwise compute again.
  Vec3 dir{0.f}, woL{0.f}, woC{0.f};
};
bool prepareConnection(const PathVertex* y, int s, const PathVertex* z, int t, PendingConnection& out);

// Fills `mis` for the path y_0 .. y_{s-1} z_{t-1} .. z_0, with the densities at the two
// connection ends and their neighbours recomputed for this path. A vertex the connection made
// itself (y_0 of next-event estimation, z_0 at the sensor) is passed as a one-vertex subpath;
// pcbpt passes the cached emitter subpath that a pool vertex ends. For s = 0, `hitEmitter` is
// the emitter that z_{t-1} stands for.
void buildMisPath(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t,
                  const Emitter* hitEmitter, MisPath& mis);
// The same for a connection that prepareConnection() made (s >= 1), from its directions.
void buildMisPath(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t,
                  const PendingConnection& connection, MisPath& mis);

}  // namespace bidir
}  // namespace lp
