#include "core/bidir/connect.h"
#include "core/accel/ray_offset.h"
#include "core/bidir/densities.h"
#include "core/bsdf/bsdf.h"
#include "core/emitter/emitter.h"
#include "core/scene/scene.h"

namespace lp {
namespace bidir {

namespace {

// The directions of a connection between surface ends, as prepareConnection() finds them.
struct ConnectionDirections {
  Vec3 dir, woL, woC;
};

// buildMisPath(); `known` holds the connection's directions when the caller has them (they are
// the same floats this function would compute: sqrtf and sqrt in double rounded to float agree).
void buildMisPathWith(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t,
                      const Emitter* hitEmitter, const ConnectionDirections* known, MisPath& mis) {
  const int n = s + t;
  MisVertex* x = mis.vertices;
  mis.n = n;
  mis.firstEmitter = s > 0 ? y[0].emitter : hitEmitter;
  for (int i = 0; i < s; ++i) x[i] = MisVertex{y[i].pdfFwd, y[i].pdfRev, y[i].delta};
  for (int j = 0; j < t; ++j) x[n - 1 - j] = MisVertex{z[j].pdfRev, z[j].pdfFwd, z[j].delta};

  if (s == 0) {
    // z_{t-1} starts the path as the emitter-side walk would have started it.
    const PathVertex& C = z[t - 1];
    const PathVertex& Cp = z[t - 2];
    x[0].pdfLight = pdfEmitterOrigin(scene, *hitEmitter, C, Cp);
    x[0].delta = false;
    x[1].pdfLight = pdfEmission(*hitEmitter, C, Cp);
  } else {
    // The connection y_{s-1} -- z_{t-1}: both ends scatter through their smooth lobes, and
    // the densities across the connection follow from the actual neighbours.
    const PathVertex& L = y[s - 1];
    const PathVertex* Lp = s >= 2 ? &y[s - 2] : nullptr;
    const PathVertex& C = z[t - 1];
    const PathVertex* Cp = t >= 2 ? &z[t - 2] : nullptr;
    // Surface ends with a neighbour: the four densities come from two local directions across
    // the connection and the walks' own wi (towards the neighbour), without recomputing them.
    const Vec3 d = C.p() - L.p();
    const double dist2 = double(glm::dot(d, d));
    if (Lp && Cp && L.kind == VertexKind::Surface && C.kind == VertexKind::Surface && L.bsdf && C.bsdf &&
        dist2 > 0.0) {
      ConnectionDirections own;
      if (!known) {
        own.dir = d / float(std::sqrt(dist2));
        own.woL = L.si.toLocal(own.dir);
        own.woC = C.si.toLocal(-own.dir);
      }
      const ConnectionDirections& k = known ? *known : own;
      const Vec3 &dir = k.dir, &woL = k.woL, &woC = k.woC;
      const double invDist2 = 1.0 / dist2;
      x[s].pdfLight = double(L.bsdf->pdf(L.si, L.si.wi, woL, TransportMode::Importance)) *
                      std::abs(double(glm::dot(C.ng(), dir))) * invDist2;
      x[s - 1].pdfSensor = double(C.bsdf->pdf(C.si, C.si.wi, woC, TransportMode::Radiance)) *
                           std::abs(double(glm::dot(L.ng(), dir))) * invDist2;
      x[s + 1].pdfLight = solidAngleToArea(C.bsdf->pdf(C.si, woC, C.si.wi, TransportMode::Importance), C, *Cp);
      x[s - 2].pdfSensor = solidAngleToArea(L.bsdf->pdf(L.si, woL, L.si.wi, TransportMode::Radiance), L, *Lp);
    } else {
      x[s].pdfLight = pdfNext(scene, Lp, L, C, TransportMode::Importance);
      x[s - 1].pdfSensor = pdfNext(scene, Cp, C, L, TransportMode::Radiance);
      if (Cp) x[s + 1].pdfLight = pdfNext(scene, &L, C, *Cp, TransportMode::Importance);
      if (Lp) x[s - 2].pdfSensor = pdfNext(scene, &C, L, *Lp, TransportMode::Radiance);
    }
    x[s - 1].delta = x[s].delta = false;
    if (s == 1 && L.emitter) x[0].pdfLight = pdfEmitterOrigin(scene, *L.emitter, L, C);
  }
  // Ends that the other walk can never hit: delta emitters and pinhole sensors.
  const PathVertex& first = s > 0 ? y[0] : z[t - 1];
  if (first.kind == VertexKind::Emitter && first.emitter && first.emitter->isDelta()) x[0].pdfSensor = 0.0;
  if (scene.sensor().isDeltaPosition()) x[n - 1].pdfLight = 0.0;
  // An emitter at infinity has no point to join to the sensor (connectSensor needs one): for
  // the two-vertex path "sky seen directly" the strategy s = 1, t = 1 does not exist, and
  // marking the sensor end as unconnectable removes exactly that strategy (s = 2 is already out).
  if (n == 2 && first.atInfinity()) x[1].delta = true;
}

}  // namespace

void buildMisPath(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t,
                  const Emitter* hitEmitter, MisPath& mis) {
  buildMisPathWith(scene, y, s, z, t, hitEmitter, nullptr, mis);
}

void buildMisPath(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t,
                  const PendingConnection& connection, MisPath& mis) {
  const ConnectionDirections known{connection.dir, connection.woL, connection.woC};
  const bool surfaceEnds = y[s - 1].kind == VertexKind::Surface;  // woL is set for these only
  buildMisPathWith(scene, y, s, z, t, nullptr, surfaceEnds ? &known : nullptr, mis);
}

Spectrum connectEmitterHit(const Scene& scene, const PathVertex* z, int t, const Emitter& emitter, MisPath& mis) {
  mis.n = 0;
  if (t < 2) return Spectrum(0.f);
  const PathVertex& C = z[t - 1];
  Spectrum Le(0.f);
  if (C.kind == VertexKind::Environment) Le = emitter.evalEnvironment(C.toSky);
  else if (C.kind == VertexKind::Surface) Le = emitter.eval(C.si, directionBetween(C, z[t - 2]));
  if (isBlack(Le)) return Spectrum(0.f);
  buildMisPath(scene, nullptr, 0, z, t, &emitter, mis);
  return C.beta * Le;
}

Spectrum connectDirect(const Scene& scene, const PathVertex* z, int t, Sampler& sampler, MisPath& mis,
                       const Emitter* chosen, bool skipJoinable) {
  mis.n = 0;
  const float uLight = sampler.next1D();
  const Point2 uPos = sampler.next2D();
  const PathVertex& C = z[t - 1];
  if (t < 2 || !canScatterSmoothly(C)) return Spectrum(0.f);
  float pmf = 0.f;
  const Emitter* e = chosen;
  if (e) pmf = scene.emitterPmf(*e);
  else e = scene.sampleEmitter(uLight, pmf);
  if (!e || !(pmf > 0.f) || (skipJoinable && cacheCanJoinEmitter(e))) return Spectrum(0.f);
  EmitterDirectSample ds;
  const Spectrum Li = e->sampleDirect(C.p(), uPos, ds);  // Le / pdf (solid angle)
  if (isBlack(Li)) return Spectrum(0.f);
  const Vec3 wo = C.si.toLocal(ds.d);
  const Spectrum f = C.bsdf->eval(C.si, C.si.wi, wo, TransportMode::Radiance);
  if (isBlack(f)) return Spectrum(0.f);
  const Ray shadow = std::isinf(ds.dist) ? spawnRay(C.si, ds.d) : spawnRayTo(C.si, ds.p, ds.n);
  if (scene.occluded(shadow)) return Spectrum(0.f);

  PathVertex y0;
  y0.kind = VertexKind::Emitter;
  y0.emitter = e;
  y0.si.p = ds.p;
  if (e->isInfinite()) {
    y0.toSky = ds.d;
    y0.si.ng = Normal3(0.f);
  } else {
    y0.si.ng = ds.n;
  }
  buildMisPath(scene, &y0, 1, z, t, nullptr, mis);
  if (mis.madeVertex) *mis.madeVertex = y0;
  return C.beta * f * std::abs(Frame::cosTheta(wo)) * Li / pmf;
}

Spectrum connectSensor(const Scene& scene, const PathVertex* y, int s, Sampler& sampler, Point2& raster,
                       MisPath& mis) {
  mis.n = 0;
  const Point2 uLens = sampler.next2D();
  if (s < 1) return Spectrum(0.f);
  const PathVertex& L = y[s - 1];
  const bool onEmitter = L.kind == VertexKind::Emitter;
  if (onEmitter ? !(L.emitter && L.emitter->isOnSurface()) : !canScatterSmoothly(L)) return Spectrum(0.f);
  SensorDirectSample sds;
  const Spectrum We = scene.sensor().sampleDirect(L.p(), uLens, sds);  // We cos / d^2 for a pinhole
  if (isBlack(We)) return Spectrum(0.f);
  Spectrum f;
  if (onEmitter) {
    f = L.emitter->eval(L.si, sds.d) * absDot(L.ng(), sds.d);
  } else {
    const Vec3 wo = L.si.toLocal(sds.d);
    f = L.bsdf->eval(L.si, L.si.wi, wo, TransportMode::Importance) * std::abs(Frame::cosTheta(wo));
  }
  if (isBlack(f)) return Spectrum(0.f);
  if (scene.occluded(spawnRayBetween(L.p(), L.ng(), sds.p, Normal3(0.f)))) return Spectrum(0.f);

  PathVertex z0;
  z0.kind = VertexKind::Sensor;
  z0.si.p = sds.p;
  z0.si.ng = Normal3(0.f);
  z0.pdfFwd = 1.0;  // position density of the pinhole
  buildMisPath(scene, y, s, &z0, 1, nullptr, mis);
  if (mis.madeVertex) *mis.madeVertex = z0;
  raster = sds.raster;
  return L.beta * f * We;
}

namespace {

// y_0 of an emitter at infinity joined to z_{t-1}: the direction y_0 stands for, with no
// distance and no cosine at y_0 (its beta holds 1 / (pmf * direction density), walk.cpp).
bool prepareSkyConnection(const PathVertex& L, const PathVertex& C, PendingConnection& out) {
  if (!L.emitter || L.emitter->isDelta()) return false;
  const Spectrum Le = L.emitter->evalEnvironment(L.toSky);
  if (isBlack(Le)) return false;
  out.dir = -L.toSky;
  const Vec3 woC = C.si.toLocal(L.toSky);
  out.woC = woC;
  const Spectrum fC = C.bsdf->eval(C.si, C.si.wi, woC, TransportMode::Radiance);
  if (isBlack(fC)) return false;
  out.value = L.beta * Le * fC * C.beta * std::abs(Frame::cosTheta(woC));
  if (isBlack(out.value)) return false;
  out.shadow = spawnRay(C.si, L.toSky);
  return true;
}

}  // namespace

bool prepareConnection(const PathVertex* y, int s, const PathVertex* z, int t, PendingConnection& out) {
  if (s < 1 || t < 2) return false;
  const PathVertex& L = y[s - 1];
  const PathVertex& C = z[t - 1];
  const bool onEmitter = L.kind == VertexKind::Emitter;
  if (!canScatterSmoothly(C)) return false;
  if (onEmitter && L.atInfinity()) return prepareSkyConnection(L, C, out);
  if (onEmitter ? !(L.emitter && L.emitter->isOnSurface()) : !canScatterSmoothly(L)) return false;
  const Vec3 d = C.p() - L.p();
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.f)) return false;
  const Vec3 dir = d / std::sqrt(dist2);
  out.dir = dir;
  Spectrum fL;
  float cosL;
  if (onEmitter) {
    fL = L.emitter->eval(L.si, dir);
    cosL = absDot(L.ng(), dir);
  } else {
    const Vec3 wo = L.si.toLocal(dir);
    out.woL = wo;
    fL = L.bsdf->eval(L.si, L.si.wi, wo, TransportMode::Importance);
    cosL = std::abs(Frame::cosTheta(wo));
  }
  if (isBlack(fL)) return false;
  const Vec3 woC = C.si.toLocal(-dir);
  out.woC = woC;
  const Spectrum fC = C.bsdf->eval(C.si, C.si.wi, woC, TransportMode::Radiance);
  if (isBlack(fC)) return false;
  out.value = L.beta * fL * fC * C.beta * (cosL * std::abs(Frame::cosTheta(woC)) / dist2);
  if (isBlack(out.value)) return false;
  out.shadow = spawnRayBetween(L.p(), L.ng(), C.p(), C.ng());
  return true;
}

Spectrum connectVertices(const Scene& scene, const PathVertex* y, int s, const PathVertex* z, int t, MisPath& mis) {
  mis.n = 0;
  PendingConnection c;
  if (!prepareConnection(y, s, z, t, c) || scene.occluded(c.shadow)) return Spectrum(0.f);
  buildMisPath(scene, y, s, z, t, c, mis);
  return c.value;
}

}  // namespace bidir
}  // namespace lp
