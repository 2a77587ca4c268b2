#include "pilot.h"
#include "core/bidir/path_storage.h"
#include "core/float_mode.h"
#include "core/integrator/integrator.h"
#include "core/scene/scene.h"
#include "core/stats.h"
#include <algorithm>
#include <cmath>
#include <sstream>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace lp {
namespace pcbpt {

namespace {
// 2^24 units per unit of luminance (values far below a pixel's noise still count; below 2^-24
// they are lost), and one value at most 2^30 (clamped beyond, and counted), so that a cell holds
// 512 clamped values before its int64 could overflow.
constexpr double FixedScale = 16777216.0;
constexpr double FixedLimit = 1073741824.0;
}  // namespace

std::string Candidate::label() const {
  if (!cache) return "bdpt";
  std::ostringstream os;
  os << "cache, innerCount " << innerCount << ", cacheRatio " << cacheRatio;
  if (cachedDirect > 0.0) os << ", directCount " << cachedDirect;
  if (!plainDirect) os << ", plainDirect false";
  if (!cacheInner) os << ", cacheInner false";
  if (connections > 0) os << ", connections " << connections;
  return os.str();
}

bidir::StrategyCounts Candidate::counts(bool lightImage) const {
  bidir::StrategyCounts c;
  c.lightImage = lightImage;
  if (cache) {
    c.innerCount = innerCount;
    c.cachedDirect = cachedDirect;
    c.plainDirect = plainDirect ? 1.0 : 0.0;
  }
  return c;
}

PilotTally::PilotTally(const Vec2i& cropOffset, const Vec2i& cropSize, int step, size_t candidates)
    : offset_(cropOffset), size_(cropSize), step_(std::max(1, step)), candidates_(candidates) {
  // Half a step in, or the crop's last pixel where the crop is narrower than that.
  start_ = Vec2i(std::min(step_ / 2, size_.x - 1), std::min(step_ / 2, size_.y - 1));
  columns_ = (size_.x - start_.x + step_ - 1) / step_;
  for (int y = start_.y; y < size_.y; y += step_)
    for (int x = start_.x; x < size_.x; x += step_) pixels_.push_back(offset_ + Vec2i(x, y));
  const size_t cells = pixels_.size() * candidates_ * 2;
  sums_.reset(new std::atomic<int64_t>[cells]);
  for (size_t i = 0; i < cells; ++i) sums_[i].store(0, std::memory_order_relaxed);
  first_.assign(cells, 0.0);
  second_.assign(cells, 0.0);
}

long PilotTally::indexOf(const Point2& raster) const {
  const double fx = std::floor(double(raster.x)) - offset_.x, fy = std::floor(double(raster.y)) - offset_.y;
  if (!(fx >= start_.x && fy >= start_.y && fx < size_.x && fy < size_.y)) return -1;
  const int x = int(fx) - start_.x, y = int(fy) - start_.y;
  if (x % step_ != 0 || y % step_ != 0) return -1;
  return long(y / step_) * columns_ + x / step_;
}

void PilotTally::add(size_t pixel, size_t candidate, double luminance, bool splat) {
  if (!(luminance > 0.0)) return;
  if (luminance > FixedLimit) {
    luminance = FixedLimit;
    clamped_.fetch_add(1, std::memory_order_relaxed);
  }
  sums_[(pixel * candidates_ + candidate) * 2 + (splat ? 1 : 0)].fetch_add(int64_t(luminance * FixedScale),
                                                                          std::memory_order_relaxed);
}

void PilotTally::endPass() {
  const size_t cells = pixels_.size() * candidates_ * 2;
  for (size_t i = 0; i < cells; ++i) {
    const double v = double(sums_[i].exchange(0, std::memory_order_relaxed)) / FixedScale;
    first_[i] += v;
    second_[i] += v * v;
  }
  ++passes_;
}

double PilotTally::variance(size_t candidate) const {
  if (passes_ < 2) return 0.0;
  const double n = double(passes_);
  auto sampleVariance = [&](size_t i) { return std::max(0.0, (second_[i] - first_[i] * first_[i] / n) / (n - 1.0)); };
  double sum = 0.0;
  for (size_t p = 0; p < pixels_.size(); ++p) {
    const size_t i = (p * candidates_ + candidate) * 2;
    sum += sampleVariance(i) + sampleVariance(i + 1) / pixelsPerPilotPixel();
  }
  return sum / double(pixels_.size());
}

double PilotTally::mean(size_t candidate) const {
  if (passes_ < 1) return 0.0;
  double sum = 0.0;
  for (size_t p = 0; p < pixels_.size(); ++p)
    sum += first_[(p * candidates_ + candidate) * 2] + first_[(p * candidates_ + candidate) * 2 + 1];
  return sum / (double(pixels_.size()) * double(passes_));
}

PilotObserver::PilotObserver(PilotTally& tally, const std::vector<Candidate>& candidates,
                             const std::vector<size_t>& kinds, const bidir::BidirOptions& options, float splatScale)
    : tally_(tally), candidates_(candidates), kinds_(kinds), options_(options), splatScale_(splatScale),
      counts_(2 * bidir::MaxSubpathVertices + 2) {}

void PilotObserver::observeAt(int s, int t, const Spectrum& value, const bidir::MisPath& mis, double,
                              const Point2& raster, bool splat, bool cached) {
  const bool inner = s >= 2 && t >= 2;
  if (options_.innerOnly && !inner) return;
  long pixel = long(pixel_);
  double lum = double(luminance(value));
  if (splat) {
    pixel = tally_.indexOf(raster);
    lum *= double(splatScale_);
  }
  if (pixel < 0 || !std::isfinite(lum) || !(lum > 0.0)) return;
  // The weights under every candidate's counts from one sweep: inner counts one here.
  const double* ones = bidir::StrategyCounts{options_.lightImage, 1.0}.fill(mis.n, counts_.data());
  const bidir::MisTerms terms = bidir::misTerms(mis.vertices, mis.n, s, ones, options_.heuristic);
  for (size_t c = 0; c < candidates_.size(); ++c) {
    const Candidate& k = candidates_[c];
    // Which candidate makes this sample: the boundary strategies all of them; bdpt's own inner
    // connections the candidate without cache, those whose cache makes s = 1 only, and every
    // candidate in a pass whose cache is unusable (which renders with bdpt's strategies); the
    // cache's connections the candidates of that cache.
    const bool cacheOn = k.cache && usable(kinds_[c]);
    bool takes = true;
    if (phase_ == Phase::BdptInner) takes = !cacheOn || !k.cacheInner;
    else if (phase_ == Phase::Cache) takes = k.cache && kinds_[c] == kind_;
    if (!takes) continue;
    // A pass whose cache cannot connect has no cached technique of s = 1 (as the render's).
    double a = 1.0, b = 0.0;
    if (cacheOn) k.counts(options_.lightImage).directCounts(mis.n, mis.firstEmitter, a, b);
    const double w = terms.weight(k.cache ? k.innerCount : 1.0, a, b, cached, options_.heuristic);
    if (w > 0.0) tally_.add(size_t(pixel), c, lum * w, splat);
  }
}


namespace {

// The pilot's own sample streams: for its caches, pass numbers no render reaches (at one pass a
// second it would take 136 years to get there); for its pixel samples, a stream of their own
// per pass and pixel (not the pixels' sample sequences, which a sobol sampler shares between
// passes), so the pilot is independent of every pass of the image and its passes of each other.
uint32_t pilotPass(int p) { return 0xFFFFFFFFu - uint32_t(p); }
constexpr uint64_t PilotStream = 0x7063627074000010ULL;

// One pilot pixel sample: the pixel's own subpaths, bdpt's strategies (the boundary ones, then
// the inner ones) and the cache's connections, each phase's rays counted; what every candidate
// would have made of them goes to the tally through the observer.
// `caches` holds one cache per distinct kind, `work` one tally per cache.
void pilotSample(const Scene& scene, const PilotSetup& setup, const std::vector<CacheConnections>& caches,
                 size_t index, const Vec2i& pixel, Sampler& sampler, PilotObserver& observer,
                 const PilotObserver::Usable& usable, std::vector<PilotWork>& work) {
  using namespace bidir;
  const BidirOptions& options = setup.options;
  PathStorage& store = threadPathStorage();
  Counters& counters = threadCounters();
  auto raysNow = [&] { return counters.rays + counters.shadowRays; };
  uint64_t mark = raysNow();
  Point2 raster;
  const Subpaths paths = traceSubpaths(scene, pixel, sampler, options, store, raster);
  MisPath mis{store.mis, 0};
  ImageBlock noBlock;
  SplatList splats;  // the observer reads the splats; nothing reaches a film
  Counters ownCounters;  // the pilot's samples are not the render's
  SampleSink sink(noBlock, splats, ownCounters, 1.f);
  static const StrategyImages noImages;
  StrategyRecorder recorder(options, StrategyCounts{options.lightImage, 1.0}, noImages, sink, store.counts);
  recorder.setObserver(&observer);
  observer.begin(index, PilotObserver::Phase::Boundary, &usable);
  runStrategies(scene, paths, raster, sampler, options, StrategySet::Boundary, mis, recorder);
  work[0].boundaryRays.fetch_add(raysNow() - mark, std::memory_order_relaxed);
  mark = raysNow();
  observer.setPhase(PilotObserver::Phase::BdptInner);
  runStrategies(scene, paths, raster, sampler, options, StrategySet::Inner, mis, recorder);
  work[0].innerRays.fetch_add(raysNow() - mark, std::memory_order_relaxed);
  uint64_t innerConnections = 0;
  for (int t = 2; t <= paths.nz; ++t)
    if (paths.z[t - 1].kind == VertexKind::Surface)
      innerConnections += uint64_t(std::max(0, std::min(paths.ny, options.maxLength() - t + 1) - 1));
  work[0].innerConnections.fetch_add(innerConnections, std::memory_order_relaxed);
  observer.setPhase(PilotObserver::Phase::Cache);
  for (size_t k = 0; k < caches.size(); ++k) {
    if (!caches[k].importanceCache.usable()) continue;
    mark = raysNow();
    observer.setCacheKind(k);
    caches[k].connect(scene, paths, raster, sampler, mis, recorder, &work[k]);
    work[k].cacheRays.fetch_add(raysNow() - mark, std::memory_order_relaxed);
  }
}

}  // namespace

PilotOutcome runPilot(const Scene& scene, const Sampler& prototype, const PilotSetup& setup) {
  const std::vector<Candidate>& candidates = setup.candidates;
  std::vector<CacheKind> kinds;
  std::vector<size_t> kindIndex(candidates.size(), 0);
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (!candidates[c].cache) continue;
    const CacheKind kind = kindOf(candidates[c]);
    const auto at = std::find(kinds.begin(), kinds.end(), kind);
    kindIndex[c] = size_t(at - kinds.begin());
    if (at == kinds.end()) kinds.push_back(kind);
  }
  std::vector<cache::ImportanceCache> caches(kinds.size());
  std::vector<CacheConnections> connectors;
  for (size_t k = 0; k < kinds.size(); ++k)
    connectors.push_back(CacheConnections{caches[k], setup.options,
                                          kinds[k].connections > 0 ? kinds[k].connections : setup.connections,
                                          setup.settings.emitterPaths, kinds[k].emitterVertices});
  const Film& film = scene.sensor().film();
  PilotTally tally(film.cropOffset(), film.cropSize(), setup.step, candidates.size());
  const double pixelScale = tally.pixelsPerPilotPixel();
  const float splatScale = float(double(film.lightImageScale()) * pixelScale);
  const CostModel m;
  std::vector<double> cost(candidates.size(), 0.0);
  // The work of one full pass with the first cache, averaged over the pilot passes: boundary
  // rays, bdpt's inner rays and connections, the cache's connection rays, draws and
  // connections, its build's rays, row entries and records.
  double split[9] = {};
  tbb::enumerable_thread_specific<std::unique_ptr<Sampler>> samplers([&] { return prototype.clone(); });
  tbb::enumerable_thread_specific<PilotObserver> observers(
      [&] { return PilotObserver(tally, candidates, kindIndex, setup.options, splatScale); });
  // Each candidate's variance of one pass over the squared mean of all (one normaliser: every
  // candidate estimates the same image), and its cost of one pass, after `passes` passes.
  auto efficiencies = [&](int passes, std::vector<double>& v, std::vector<double>& perPass) {
    double mean = 0.0;
    for (size_t c = 0; c < candidates.size(); ++c) mean += tally.mean(c) / double(candidates.size());
    std::vector<double> e(candidates.size());
    v.assign(candidates.size(), 0.0);
    perPass.assign(candidates.size(), 0.0);
    for (size_t c = 0; c < candidates.size(); ++c) {
      v[c] = mean > 0.0 ? tally.variance(c) / (mean * mean) : 0.0;  // no light at all: 0, bdpt wins the tie
      perPass[c] = cost[c] / double(passes);
      e[c] = v[c] * perPass[c];
    }
    return e;
  };
  // The least variance x cost; the candidates' order (bdpt first) settles ties.
  auto best = [](const std::vector<double>& e) { return size_t(std::min_element(e.begin(), e.end()) - e.begin()); };
  int done = 0;
  for (int p = 0; p < setup.passes; ++p) {
    const uint32_t pass = pilotPass(p);
    std::vector<double> builds(caches.size(), 0.0), buildRays(caches.size(), 0.0), entries(caches.size(), 0.0);
    PilotObserver::Usable usable;
    for (size_t k = 0; k < caches.size(); ++k) {
      cache::CacheSettings settings = setup.settings;
      settings.cacheRatio = kinds[k].ratio;
      settings.emitterVertices = kinds[k].emitterVertices;
      settings.innerVertices = kinds[k].innerVertices;
      const Counters before = totalCounters();
      caches[k].build(scene, prototype, pass, settings);
      const Counters after = totalCounters();
      const cache::CacheStats& st = caches[k].stats();
      usable.push_back(caches[k].usable());
      buildRays[k] = double(after.rays - before.rays + after.shadowRays - before.shadowRays);
      entries[k] = double(st.records) * double(st.poolVertices);
      builds[k] = m.buildRay * buildRays[k] + m.rowEntry * entries[k];
    }
    std::vector<PilotWork> work(std::max<size_t>(1, caches.size()));
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tally.pixelCount(), 16), [&](const tbb::blocked_range<size_t>& r) {
      setRenderFloatMode();
      Sampler& sampler = *samplers.local();
      PilotObserver& observer = observers.local();
      for (size_t i = r.begin(); i != r.end(); ++i) {
        sampler.startStream(PilotStream, (uint64_t(p) << 32) | uint64_t(i));
        pilotSample(scene, setup, connectors, i, tally.pixel(i), sampler, observer, usable, work);
      }
    });
    tally.endPass();
    auto count = [&](const std::atomic<uint64_t>& a) { return pixelScale * double(a.load()); };
    const double boundary = count(work[0].boundaryRays);
    const double bdptInner = m.connectionRay * count(work[0].innerRays);
    if (!caches.empty()) {
      const double parts[9] = {count(work[0].boundaryRays),  count(work[0].innerRays),
                               count(work[0].innerConnections), count(work[0].cacheRays),
                               count(work[0].cacheDraws),    count(work[0].cacheConnections),
                               buildRays[0],                 entries[0],
                               double(caches[0].stats().records)};
      for (int k = 0; k < 9; ++k) split[k] += parts[k];
    }
    for (size_t c = 0; c < candidates.size(); ++c) {
      const Candidate& cand = candidates[c];
      const size_t k = kindIndex[c];
      // A pass whose cache cannot connect renders with bdpt's strategies, after building it; a
      // cache of emitter points only leaves the inner paths to bdpt's connections.
      const bool cached = cand.cache && caches[k].usable();
      cost[c] += boundary + (cached && cand.cacheInner ? 0.0 : bdptInner) +
                 (cached ? m.connectionRay * count(work[k].cacheRays) + m.draw * count(work[k].cacheDraws) : 0.0) +
                 (cand.cache ? builds[k] : 0.0);
    }
    done = p + 1;
    // A clear winner after two passes (more than twice as efficient as every other candidate)
    // ends the pilot early: on the scenes where the cache cannot pay, this halves its cost.
    if (done >= 2 && done < setup.passes) {
      std::vector<double> v, perPass;
      const std::vector<double> e = efficiencies(done, v, perPass);
      const size_t b = best(e);
      bool clear = true;
      for (size_t c = 0; c < e.size(); ++c)
        if (c != b && !(e[c] > 2.0 * e[b])) clear = false;
      if (clear) break;
    }
  }
  PilotOutcome out;
  std::vector<double> v, perPass;
  const std::vector<double> e = efficiencies(done, v, perPass);
  out.chosen = best(e);
  out.passes = done;
  std::ostringstream report;
  for (size_t c = 0; c < candidates.size(); ++c)
    report << (c ? "; " : "") << candidates[c].label() << ": V " << v[c] << ", cost " << perPass[c];
  out.candidates = report.str();
  for (double& x : split) x /= double(std::max(1, done));
  std::ostringstream w;
  w << "with cacheRatio " << (kinds.empty() ? 0.0 : kinds[0].ratio) << ": boundary rays " << split[0] << ", bdpt inner rays " << split[1] << ", bdpt inner connections " << split[2]
    << ", cache connection rays " << split[3] << ", draws " << split[4] << ", cache connections " << split[5]
    << ", cache build rays " << split[6] << ", row entries " << split[7] << ", records " << split[8];
  out.work = w.str();
  out.pixels = tally.pixelCount();
  out.clamped = tally.clamped();
  return out;
}

}  // namespace pcbpt
}  // namespace lp
