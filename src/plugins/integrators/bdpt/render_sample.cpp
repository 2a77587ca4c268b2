// One pixel sample of `bdpt`: a sensor subpath and an emitter subpath, then every strategy
// (s, t) with s + t - 1 <= maxDepth, each weighted by MIS over all strategies of its path.
#include "bdpt.h"
#include "core/bidir/connect.h"
#include "core/bidir/path_storage.h"
#include "core/bidir/walk.h"
#include "core/emitter/emitter.h"
#include "core/scene/scene.h"

namespace lp {

void BidirectionalPathTracer::renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler,
                                           SampleSink& sink) const {
  using namespace bidir;
  PathStorage& store = threadPathStorage();
  const Point2 raster = Point2(pixel) + sampler.next2D();
  Ray ray;
  const Spectrum sensorWeight = scene.sensor().sampleRay(raster, sampler.next2D(), ray);
  const int nz = traceSensorPath(scene, ray, sensorWeight, sampler, {options_.sensorVertices(), options_.rrDepth},
                                 store.sensor);
  const int ny = traceEmitterPath(scene, sampler, {options_.emitterVertices(), options_.rrDepth}, store.emitter);
  const PathVertex* z = store.sensor;
  const PathVertex* y = store.emitter;
  const int maxLength = options_.maxDepth < 0 ? 1 << 30 : options_.maxDepth;
  const bool inner = options_.innerOnly;
  MisPath mis{store.mis, 0};

  Spectrum L(0.f);
  // Records one strategy's sample: weighted into the result, both forms into the debug images.
  auto account = [&](int s, int t, const Spectrum& value, const Point2& where, bool splat) {
    if (isBlack(value) || mis.n == 0) return;
    const double w = weight(mis.vertices, mis.n, s, store.counts);
    const Spectrum weighted = value * float(w);
    const bool keep = !inner || (s >= 2 && t >= 2);
    if (keep) {
      if (splat) sink.splat(where, weighted * splatScale_);
      else L += weighted;
    }
    if (images_.enabled()) {
      // Light-tracing samples carry the crop's light-path density in the debug images too.
      const float scale = splat ? splatScale_ : 1.f;
      images_.add(s, t, where, keep ? weighted * scale : Spectrum(0.f), value * scale);
    }
  };

  for (int t = 2; t <= nz; ++t) {
    const PathVertex& C = z[t - 1];
    // s = 0: the sensor subpath found an emitter by itself.
    if (C.kind == VertexKind::Environment) {
      for (const Emitter* e : scene.infiniteEmitters()) account(0, t, connectEmitterHit(scene, z, t, *e, mis), raster, false);
    } else if (C.emitter) {
      account(0, t, connectEmitterHit(scene, z, t, *C.emitter, mis), raster, false);
    }
    if (C.kind != VertexKind::Surface) continue;
    // s = 1: next-event estimation; without sampleDirect, the emitter subpath's own y_0 (its
    // point on a surface emitter, or a direct sample of the emitter it chose when that has no
    // surface), so that each emitter is estimated exactly once, with the walk's selection pmf.
    if (t <= maxLength) {
      Spectrum value(0.f);
      if (options_.sampleDirect) value = connectDirect(scene, z, t, sampler, mis);
      else if (ny >= 1 && y[0].emitter->isOnSurface()) value = connectVertices(scene, y, 1, z, t, mis);
      else if (ny >= 1) value = connectDirect(scene, z, t, sampler, mis, y[0].emitter);
      account(1, t, value, raster, false);
    }
    // s >= 2: connect the two subpaths' end vertices.
    for (int s = 2; s <= ny && s + t - 1 <= maxLength; ++s) account(s, t, connectVertices(scene, y, s, z, t, mis), raster, false);
  }
  // t = 1: light tracing into the light image.
  if (options_.lightImage)
    for (int s = 1; s <= ny && s <= maxLength; ++s) {
      Point2 where;
      const Spectrum value = connectSensor(scene, y, s, sampler, where, mis);
      account(s, 1, value, where, true);
    }
  sink.add(raster, L);
}

}  // namespace lp
