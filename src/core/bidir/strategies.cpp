#include "core/bidir/strategies.h"
#include "core/bidir/walk.h"
#include "core/emitter/emitter.h"
#include "core/scene/scene.h"
#include <cmath>

namespace lp {
namespace bidir {

void StrategyCounts::directCounts(int n, const Emitter* first, double& a, double& b) const {
  const bool two = cachedDirect > 0.0 && n >= 3 && cacheCanJoinEmitter(first);
  a = two ? plainDirect : 1.0;
  b = two ? cachedDirect : 0.0;
}

const double* StrategyCounts::fill(int n, double* counts, const Emitter* first, MisHeuristic h) const {
  double a = 1.0, b = 0.0;
  directCounts(n, first, a, b);
  const bool directOne = a == 1.0 && b == 0.0;
  if (lightImage && innerCount == 1.0 && directOne) return nullptr;
  for (int s = 0; s <= n; ++s) counts[s] = (s >= 2 && n - s >= 2) ? innerCount : 1.0;
  if (!directOne) counts[1] = h == MisHeuristic::Power ? std::sqrt(a * a + b * b) : a + b;  // n >= 3 here
  if (!lightImage) counts[n - 1] = 0.0;  // s = n - 1 is t = 1
  return counts;
}

double StrategyCounts::share(int n, int s, bool cached, const Emitter* first, MisHeuristic h) const {
  if (s != 1 || n < 3) return 1.0;
  double a = 1.0, b = 0.0;
  directCounts(n, first, a, b);
  const double own = cached ? b : a;
  if (h == MisHeuristic::Power) return own * own / (a * a + b * b);
  return own / (a + b);
}

double StrategyCounts::weight(const MisPath& mis, int s, bool cached, MisHeuristic h, double* scratch) const {
  const double w = misWeight(mis.vertices, mis.n, s, fill(mis.n, scratch, mis.firstEmitter, h), h);
  return w > 0.0 ? w * share(mis.n, s, cached, mis.firstEmitter, h) : 0.0;
}

StrategyRecorder::StrategyRecorder(const BidirOptions& options, const StrategyCounts& counts,
                                   const StrategyImages& images, SampleSink& sink, double* countScratch)
    : options_(options), images_(images), sink_(sink), counts_(counts), countScratch_(countScratch) {}

void StrategyRecorder::record(int s, int t, const Spectrum& value, const MisPath& mis, const Point2& raster,
                              bool splat, bool cached) {
  if (isBlack(value)) return;  // the connection functions fill `mis` for every non-black sample
  const double w = counts_.weight(mis, s, cached, options_.heuristic, countScratch_);
  if (observer_) observer_->observeAt(s, t, value, mis, w, raster, splat, cached);
  const Spectrum weighted = value * float(w);
  const bool keep = !options_.innerOnly || (s >= 2 && t >= 2);
  if (keep) {
    if (splat) sink_.splat(raster, weighted);
    else pixel_ += weighted;
  }
  if (images_.enabled()) {
    images_.add(s, t, raster, keep ? weighted : Spectrum(0.f), value, splat);
    const int part = part_ == InnerOrBoundary ? (s >= 2 && t >= 2 ? 0 : 1) : part_;
    images_.addToPart(part, raster, keep ? weighted : Spectrum(0.f), splat);
  }
}

Subpaths traceSubpaths(const Scene& scene, const Vec2i& pixel, Sampler& sampler, const BidirOptions& options,
                       PathStorage& store, Point2& raster) {
  raster = Point2(pixel) + sampler.next2D();
  Ray ray;
  const Spectrum sensorWeight = scene.sensor().sampleRay(raster, sampler.next2D(), ray);
  Subpaths paths;
  paths.z = store.sensor;
  paths.nz = traceSensorPath(scene, ray, sensorWeight, sampler, {options.sensorVertices(), options.rrDepth}, store.sensor);
  paths.y = store.emitter;
  paths.ny = traceEmitterPath(scene, sampler, {options.emitterVertices(), options.rrDepth}, store.emitter);
  return paths;
}

void runStrategies(const Scene& scene, const Subpaths& paths, const Point2& raster, Sampler& sampler,
                   const BidirOptions& options, StrategySet which, MisPath& mis, StrategyRecorder& out,
                   bool joinableDirect) {
  const PathVertex* z = paths.z;
  const PathVertex* y = paths.y;
  const int nz = paths.nz, ny = paths.ny;
  const int maxLength = options.maxLength();
  for (int t = 2; t <= nz; ++t) {
    const PathVertex& C = z[t - 1];
    if (which == StrategySet::Inner) {
      if (C.kind == VertexKind::Surface)
        for (int s = 2; s <= ny && s + t - 1 <= maxLength; ++s)
          out.record(s, t, connectVertices(scene, y, s, z, t, mis), mis, raster, false);
      continue;
    }
    // s = 0: the sensor subpath found an emitter by itself.
    if (C.kind == VertexKind::Environment) {
      for (const Emitter* e : scene.infiniteEmitters())
        out.record(0, t, connectEmitterHit(scene, z, t, *e, mis), mis, raster, false);
    } else if (C.emitter) {
      out.record(0, t, connectEmitterHit(scene, z, t, *C.emitter, mis), mis, raster, false);
    }
    if (C.kind != VertexKind::Surface) continue;
    // s = 1: next-event estimation; without sampleDirect, the emitter subpath's own y_0 (its
    // point on a surface emitter, or a direct sample of the emitter it chose when that has no
    // surface), so that each emitter is estimated exactly once, with the walk's selection pmf.
    if (t <= maxLength) {
      Spectrum value(0.f);
      const bool skip = !joinableDirect;
      if (options.sampleDirect) value = connectDirect(scene, z, t, sampler, mis, nullptr, skip);
      else if (ny >= 1 && skip && cacheCanJoinEmitter(y[0].emitter)) value = Spectrum(0.f);
      else if (ny >= 1 && y[0].emitter->isOnSurface()) value = connectVertices(scene, y, 1, z, t, mis);
      else if (ny >= 1) value = connectDirect(scene, z, t, sampler, mis, y[0].emitter, skip);
      out.record(1, t, value, mis, raster, false);
    }
    // s >= 2: connect the two subpaths' end vertices.
    if (which == StrategySet::All)
      for (int s = 2; s <= ny && s + t - 1 <= maxLength; ++s)
        out.record(s, t, connectVertices(scene, y, s, z, t, mis), mis, raster, false);
  }
  // t = 1: light tracing into the light image.
  if (options.lightImage && which != StrategySet::Inner)
    for (int s = 1; s <= ny && s <= maxLength; ++s) {
      Point2 where;
      const Spectrum value = connectSensor(scene, y, s, sampler, where, mis);
      out.record(s, 1, value, mis, where, true);
    }
}

}  // namespace bidir
}  // namespace lp
