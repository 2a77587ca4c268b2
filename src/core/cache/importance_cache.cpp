#include "core/cache/importance_cache.h"
#include "core/accel/ray_offset.h"
#include "core/bidir/connect.h"
#include "core/scene/scene.h"
#include <chrono>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace lp {
namespace cache {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Sampler streams of the cache, apart from every pixel's and from each other.
constexpr uint64_t EmitterStream = 0x7063627074000001ULL, SensorStream = 0x7063627074000002ULL,
                   JitterStream = 0x7063627074000003ULL;
uint64_t streamIndex(uint32_t pass, size_t i) { return (uint64_t(pass) << 32) | uint64_t(i); }

float finiteWeight(const Spectrum& v) {
  const float w = luminance(v);
  return w > 0.f && std::isfinite(w) ? w : 0.f;
}

float emitterWeight(const bidir::PathVertex& L, const bidir::PathVertex& R, bool recordBsdf) {
  Vec3 dir;  // from L towards R
  Spectrum v;
  if (L.atInfinity()) {
    dir = -L.toSky;
    v = L.beta * L.emitter->evalEnvironment(L.toSky) * std::abs(glm::dot(R.si.shading.n, dir));
  } else {
    const Vec3 d = R.p() - L.p();
    const float dist2 = glm::dot(d, d);
    if (!(dist2 > 0.f)) return 0.f;
    dir = d / std::sqrt(dist2);
    v = L.beta * L.emitter->eval(L.si, dir) *
        (absDot(L.ng(), dir) * std::abs(glm::dot(R.si.shading.n, dir)) / dist2);
  }
  if (recordBsdf) v *= R.bsdf->eval(R.si, R.si.wi, R.si.toLocal(-dir), TransportMode::Radiance);
  return finiteWeight(v);
}

// The record's weight for one pool vertex before visibility: the luminance of the connection's
// throughput without the record path's own prefix (thesis, eq. 3.6: only this part of the full
// path's contribution depends on the choice of the emitter subpath).
// For an emitter vertex y_0 the same with its emitted radiance in place of the BSDF (and, at
// infinity, neither distance nor cosine at y_0: it stands for a direction).
float unoccludedWeight(const bidir::PathVertex& L, const bidir::PathVertex& R, bool recordBsdf) {
  if (L.kind == bidir::VertexKind::Emitter) return emitterWeight(L, R, recordBsdf);
  const Vec3 d = R.p() - L.p();
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.f)) return 0.f;
  const Vec3 dir = d / std::sqrt(dist2);
  const Vec3 woL = L.si.toLocal(dir);
  // Without the record's BSDF only the cosine at the record is needed, not its local direction.
  const float cosR = std::abs(glm::dot(R.si.shading.n, dir));
  Spectrum v = L.beta * L.bsdf->eval(L.si, L.si.wi, woL, TransportMode::Importance) *
               (std::abs(Frame::cosTheta(woL)) * cosR / dist2);
  if (recordBsdf) v *= R.bsdf->eval(R.si, R.si.wi, R.si.toLocal(-dir), TransportMode::Radiance);
  const float w = luminance(v);
  return w > 0.f && std::isfinite(w) ? w : 0.f;
}

// Per-thread room for one record's row: weights, and the visibility rays of the non-zero ones.
struct RowScratch {
  std::vector<float> weights;
  std::vector<Ray> rays;
  std::vector<uint32_t> rayOwner;
  std::vector<uint8_t> blocked;
};

// Fills w[j] for every pool vertex j: the unoccluded weight, zeroed where the connection is
// blocked. Returns the number of shadow rays traced. With `stream`, the record's rays (which all
// end at the record) go to Embree as one stream query; otherwise one query each.
uint64_t recordRow(const Scene& scene, const EmitterPool& pool, const std::vector<OffsetPoint>& poolOffsets,
                   const bidir::PathVertex& R, bool recordBsdf, bool stream, RowScratch& sc) {
  const size_t P = pool.size();
  sc.weights.resize(P);
  sc.rays.clear();
  sc.rayOwner.clear();
  const OffsetPoint target(R.p(), R.ng());
  for (size_t j = 0; j < P; ++j) {
    const bidir::PathVertex& L = pool.end(j);
    const float w = unoccludedWeight(L, R, recordBsdf);
    sc.weights[j] = w;
    if (w > 0.f) {
      // Towards an emitter at infinity the ray leaves the record along the direction.
      sc.rays.push_back(L.atInfinity() ? spawnRay(R.si, L.toSky) : spawnRayBetween(poolOffsets[j], target));
      sc.rayOwner.push_back(uint32_t(j));
    }
  }
  const size_t n = sc.rays.size();
  sc.blocked.resize(n);
  if (stream) {
    scene.occluded(sc.rays.data(), n, sc.blocked.data());
  } else {
    for (size_t i = 0; i < n; ++i) sc.blocked[i] = scene.occluded(sc.rays[i]) ? 1 : 0;
  }
  for (size_t i = 0; i < n; ++i)
    if (sc.blocked[i]) sc.weights[sc.rayOwner[i]] = 0.f;
  return n;
}

}  // namespace

void ImportanceCache::build(const Scene& scene, const Sampler& prototype, uint32_t pass, const CacheSettings& s) {
  settings_ = s;
  stats_ = CacheStats{};
  tbb::enumerable_thread_specific<std::unique_ptr<Sampler>> samplers([&] { return prototype.clone(); });
  const int walkCapacity = std::max(s.sensorWalk.maxVertices, s.emitterWalk.maxVertices);
  tbb::enumerable_thread_specific<std::vector<bidir::PathVertex>> walks([&] {
    return std::vector<bidir::PathVertex>(size_t(walkCapacity));
  });

  // 1. M emitter subpaths and their connectable vertices.
  auto t0 = Clock::now();
  const size_t M = size_t(std::max(1, s.emitterPaths));
  pool_.reset(M);
  tbb::parallel_for(size_t(0), M, [&](size_t m) {
    Sampler& sampler = *samplers.local();
    std::vector<bidir::PathVertex>& walk = walks.local();
    sampler.startStream(EmitterStream, streamIndex(pass, m));
    pool_.setPath(m, walk.data(), bidir::traceEmitterPath(scene, sampler, s.emitterWalk, walk.data()));
  });
  pool_.collect(s.emitterVertices, s.innerVertices);
  stats_.emitterSeconds = secondsSince(t0);

  // 2. C sensor subpaths from pixels spread evenly over the rendered window (one random offset
  // per pass shifts the whole regular pattern); every connectable vertex with t >= 2 is a record.
  t0 = Clock::now();
  const Film& film = scene.sensor().film();
  const Vec2i off = film.cropOffset(), size = film.cropSize();
  const size_t pixels = size_t(size.x) * size_t(size.y);
  const size_t C = std::max<size_t>(1, size_t(std::llround(s.cacheRatio * double(pixels))));
  Sampler& jitterSampler = *samplers.local();
  jitterSampler.startStream(JitterStream, pass);
  const double jitter = jitterSampler.next1D();
  std::vector<std::vector<bidir::PathVertex>> perPath(C);
  tbb::parallel_for(size_t(0), C, [&](size_t i) {
    Sampler& sampler = *samplers.local();
    std::vector<bidir::PathVertex>& walk = walks.local();
    sampler.startStream(SensorStream, streamIndex(pass, i));
    const size_t idx = std::min(pixels - 1, size_t((double(i) + jitter) * double(pixels) / double(C)));
    const Point2 raster(float(off.x + int(idx % size_t(size.x))) + sampler.next1D(),
                        float(off.y + int(idx / size_t(size.x))) + sampler.next1D());
    Ray ray;
    const Spectrum weight = scene.sensor().sampleRay(raster, sampler.next2D(), ray);
    if (isBlack(weight)) return;
    const int n = bidir::traceSensorPath(scene, ray, weight, sampler, s.sensorWalk, walk.data());
    for (int t = 2; t <= n; ++t)
      if (bidir::canScatterSmoothly(walk[size_t(t - 1)])) perPath[i].push_back(walk[size_t(t - 1)]);
  });
  std::vector<bidir::PathVertex> recordVertices;
  for (const auto& p : perPath) recordVertices.insert(recordVertices.end(), p.begin(), p.end());
  stats_.sensorSeconds = secondsSince(t0);

  // 3. One distribution per record over the pool (each row depends on its record alone).
  t0 = Clock::now();
  const size_t R = recordVertices.size(), P = pool_.size();
  cdfs_.reset(P > 0 ? R : 0, P);
  tbb::enumerable_thread_specific<RowScratch> scratch;
  tbb::enumerable_thread_specific<uint64_t> rays(0);
  std::vector<OffsetPoint> poolOffsets(P);  // every row's rays start at the same P points
  for (size_t j = 0; j < P; ++j) poolOffsets[j] = OffsetPoint(pool_.end(j).p(), pool_.end(j).ng());
  if (P > 0)
    tbb::parallel_for(size_t(0), R, [&](size_t r) {
      RowScratch& sc = scratch.local();
      rays.local() +=
          recordRow(scene, pool_, poolOffsets, recordVertices[r], s.recordBsdf, s.streamShadowRays, sc);
      cdfs_.setRow(r, sc.weights.data());
    });
  cdfs_.seal();
  std::vector<CacheRecord> records(R);
  for (size_t r = 0; r < R; ++r) records[r] = CacheRecord{recordVertices[r].p(), arrivalNormal(recordVertices[r])};
  records_.build(std::move(records));
  if (s.gridCellsPerRecord > 0.0) records_.buildGrid(s.knn, s.gridCellsPerRecord);
  stats_.cdfSeconds = secondsSince(t0);

  for (uint64_t n : rays) stats_.shadowRays += n;
  stats_.records = R;
  stats_.poolVertices = P;
  stats_.bytes = cdfs_.bytes() + records_.bytes() + pool_.bytes();
}

void ImportanceCache::clear() {
  pool_.reset(0);
  records_.build({});
  cdfs_.reset(0, 0);
  stats_ = CacheStats{};
}

Normal3 arrivalNormal(const bidir::PathVertex& v) {
  const Normal3 n = v.ng();
  return glm::dot(n, v.si.toWorld(v.si.wi)) < 0.f ? -n : n;
}

bool parseInterpolation(const std::string& name, Interpolation& out) {
  if (name == "equal") out = Interpolation::Equal;
  else if (name == "distance") out = Interpolation::Distance;
  else if (name == "normal") out = Interpolation::Normal;
  else return false;
  return true;
}

const char* interpolationName(Interpolation i) {
  return i == Interpolation::Distance ? "distance" : i == Interpolation::Normal ? "normal" : "equal";
}

ConnectionMixture ImportanceCache::mixtureAt(const Point3& p, const Normal3& n, size_t* rows, double* weights) const {
  float d2[MaxNeighbours];
  const int k = records_.nearest(p, std::min(settings_.knn, MaxNeighbours), rows, d2);
  // Any weights are correct (q is evaluated for what was drawn); they only decide how well q
  // follows the query point's own distribution. All-zero weights fall back to equal ones.
  double total = 0.0;
  for (int i = 0; i < k; ++i) {
    double w = 1.0;
    if (settings_.interpolation == Interpolation::Distance) {
      const double far = double(d2[k - 1]);  // the farthest of the k, closest first
      w = far > 0.0 ? 1.0 - double(d2[i]) / (2.0 * far) : 1.0;
    } else if (settings_.interpolation == Interpolation::Normal) {
      w = std::max(0.0, double(glm::dot(n, records_.record(rows[i]).n)));
    }
    weights[i] = w;
    total += w;
  }
  for (int i = 0; i < k; ++i) weights[i] = total > 0.0 ? weights[i] / total : 1.0 / double(k);
  return ConnectionMixture(cdfs_, rows, weights, k, settings_.uniformShare);
}

}  // namespace cache
}  // namespace lp
