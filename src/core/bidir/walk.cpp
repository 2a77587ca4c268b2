#include "core/bidir/walk.h"
#include "core/accel/ray_offset.h"
#include "core/bidir/densities.h"
#include "core/bsdf/bsdf.h"
#include "core/emitter/emitter.h"
#include "core/scene/scene.h"

namespace lp {
namespace bidir {

namespace {

// Whether the walk from the other end can reach this start vertex at all.
bool reachableFromOtherEnd(const Scene& scene, const PathVertex& v) {
  if (v.kind == VertexKind::Sensor) return !scene.sensor().isDeltaPosition();
  if (v.kind == VertexKind::Emitter) return v.emitter && !v.emitter->isDelta();
  return true;
}

// Continues a walk whose last vertex is out[n - 1] along `ray`. `pdfDir` is the solid-angle
// density of ray.d at that vertex; for a start at infinity it is the disk density instead.
int walk(const Scene& scene, Ray ray, Spectrum beta, double pdfDir, Sampler& sampler, TransportMode mode,
         const WalkLimits& limits, PathVertex* out, int n) {
  Spectrum scattering(1.f);  // product of BSDF weights: what Russian roulette looks at
  float eta = 1.f;
  while (n < limits.maxVertices) {
    PathVertex& prev = out[n - 1];
    PathVertex& cur = out[n];
    cur = PathVertex{};
    if (!scene.intersect(ray, cur.si)) {
      if (mode == TransportMode::Radiance && !scene.infiniteEmitters().empty()) {
        cur.kind = VertexKind::Environment;
        cur.toSky = ray.d;
        cur.si.p = ray.o;
        cur.si.ng = Normal3(0.f);
        cur.beta = beta;
        cur.pdfFwd = pdfDir;  // at infinity: per solid angle
        ++n;
      }
      break;
    }
    cur.kind = VertexKind::Surface;
    cur.bsdf = cur.si.shape->bsdf();
    cur.emitter = cur.si.shape->emitter();
    cur.beta = beta;
    cur.pdfFwd = prev.atInfinity() ? pdfDir * std::abs(double(glm::dot(cur.si.ng, ray.d)))
                                   : solidAngleToArea(pdfDir, prev, cur);
    ++n;
    if (n >= limits.maxVertices || !cur.bsdf) break;

    BSDFSample bs;
    const float uLobe = sampler.next1D();
    if (!cur.bsdf->sample(cur.si, cur.si.wi, uLobe, sampler.next2D(), mode, bs)) break;
    const Vec3 wo = cur.si.toWorld(bs.wo);
    cur.delta = bs.isDelta();
    // A delta lobe's density is a convention (BSDFSample::pdf); the same value stands for both
    // directions so that it cancels in the MIS ratios.
    const double pdfRevDir = cur.delta ? bs.pdf : cur.bsdf->pdfReverse(cur.si, cur.si.wi, bs.wo, mode);
    prev.pdfRev = reachableFromOtherEnd(scene, prev) ? solidAngleToArea(pdfRevDir, cur, prev) : 0.0;
    beta *= bs.weight;
    scattering *= bs.weight;
    eta *= bs.eta;
    pdfDir = bs.pdf;
    ray = spawnRay(cur.si, wo);

    if (n > limits.rrDepth) {  // the next vertex would lie deeper than rrDepth
      const float etaFactor = mode == TransportMode::Radiance ? eta * eta : 1.f;
      const float q = std::min(maxComponent(scattering) * etaFactor, 0.95f);
      if (!(sampler.next1D() < q)) break;
      beta /= q;
      scattering /= q;
    }
  }
  return n;
}

}  // namespace

int traceSensorPath(const Scene& scene, const Ray& ray, const Spectrum& weight, Sampler& sampler,
                    const WalkLimits& limits, PathVertex* out) {
  PathVertex& z0 = out[0];
  z0 = PathVertex{};
  z0.kind = VertexKind::Sensor;
  z0.si.p = ray.o;
  z0.si.ng = Normal3(0.f);
  z0.beta = weight;
  float pdfPos = 0.f, pdfDir = 0.f;
  scene.sensor().pdfWe(ray, pdfPos, pdfDir);
  z0.pdfFwd = pdfPos;
  z0.pdfRev = 0.0;
  if (limits.maxVertices < 2 || isBlack(weight)) return 1;
  return walk(scene, ray, weight, pdfDir, sampler, TransportMode::Radiance, limits, out, 1);
}

int traceEmitterPath(const Scene& scene, Sampler& sampler, const WalkLimits& limits, PathVertex* out) {
  float pmf = 0.f;
  const Emitter* e = scene.sampleEmitter(sampler.next1D(), pmf);
  const Point2 uPos = sampler.next2D();
  const Point2 uDir = sampler.next2D();
  if (!e || !(pmf > 0.f) || limits.maxVertices < 1) return 0;
  EmitterRaySample rs;
  const Spectrum weight = e->sampleRay(uPos, uDir, rs);
  if (isBlack(weight) || !(rs.pdfPos > 0.f)) return 0;
  PathVertex& y0 = out[0];
  y0 = PathVertex{};
  y0.kind = VertexKind::Emitter;
  y0.emitter = e;
  if (e->isOnSurface()) {
    y0.si = rs.si;  // uv and frame of the sampled point: connections evaluate Le there
  } else {
    y0.si.shape = e->shape();
    y0.si.ng = e->isInfinite() ? Normal3(0.f) : rs.n;
    if (y0.si.ng != Normal3(0.f)) y0.si.shading = Frame(rs.n);
  }
  y0.si.p = rs.ray.o;
  if (e->isInfinite()) y0.toSky = -rs.ray.d;
  // At infinity y_0 stands for its direction (the disk point only places the ray): a connection
  // to it (pcbpt's cache, cacheDirect) divides by the density of that direction.
  y0.beta = Spectrum(1.f / (pmf * (e->isInfinite() ? rs.pdfDir : rs.pdfPos)));
  y0.pdfFwd = double(pmf) * rs.pdfPos;  // refined below once the next vertex is known
  y0.pdfRev = 0.0;
  if (limits.maxVertices < 2) return 1;
  Ray ray = rs.ray;
  if (!e->isInfinite()) ray.o = offsetRayOrigin(rs.ray.o, rs.n, rs.ray.d);
  const double pdfFirst = e->isInfinite() ? double(rs.pdfPos) : double(rs.pdfDir);
  const int n = walk(scene, ray, weight / pmf, pdfFirst, sampler, TransportMode::Importance, limits, out, 1);
  if (n >= 2) out[0].pdfFwd = pdfEmitterOrigin(scene, *e, out[0], out[1]);
  return n;
}

}  // namespace bidir
}  // namespace lp
