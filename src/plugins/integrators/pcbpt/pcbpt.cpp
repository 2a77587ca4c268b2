// `pcbpt`: Probabilistic Connections for Bidirectional Path Tracing (Popov, Ramamoorthi, Durand,
// Drettakis, EGSR 2015), as the thesis's Algorithms 4.1 and 4.2 put it: per pass an importance
// cache (core/cache); per pixel sample the strategies with s < 2 or t < 2 exactly as bdpt makes
// them, with the pixel's own emitter subpath, and for every sensor vertex with t >= 2, K
// connections to cached emitter vertices drawn from the cache's interpolated distribution q,
// each adding w * f / (K * M * q(j) * p) (thesis, eq. 3.4). MIS: the modified balance heuristic
// (eq. 3.7, 3.8) through per-strategy sample counts; the weights ignore q (thesis, sec. 3.3).
#include "pilot.h"
#include "core/bidir/path_storage.h"
#include "core/bidir/strategies.h"
#include "core/cache/importance_cache.h"
#include "core/float_mode.h"
#include "core/integrator/integrator.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include "core/scene/scene.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace lp {
namespace {

class ProbabilisticConnections final : public Integrator {
 public:
  explicit ProbabilisticConnections(const Properties& props) : options_(bidir::readBidirOptions(props)) {
    cache::CacheSettings& c = settings_;
    c.emitterPaths = props.getInt32("emitterPaths", 100);
    connections_ = props.getInt32("connections", 10);
    c.cacheRatio = props.getFloat("cacheRatio", 0.04f);
    c.knn = props.getInt32("knn", 6);
    c.uniformShare = props.getFloat("uniformShare", 0.25f);
    c.recordBsdf = props.getBool("recordBsdf", false);
    const std::string interpolation = props.getString("interpolation", "equal");
    if (!cache::parseInterpolation(interpolation, c.interpolation))
      props.fail("interpolation", "must be \"equal\", \"distance\" or \"normal\", not \"" + interpolation + "\"");
    c.streamShadowRays = props.getBool("streamShadowRays", true);
    // A count may come as <integer>, <float> or <string> (-P misCounts=16 makes an integer).
    const bool numericCounts = props.has("misCounts") && (props.type("misCounts") == PropertyType::Integer ||
                                                          props.type("misCounts") == PropertyType::Float);
    misCounts_ = numericCounts ? numberText(props.getFloat("misCounts")) : props.getString("misCounts", "correlated");
    autoSelect_ = props.getBool("autoSelect", false);
    const bool oneAutoCount = props.has("autoCounts") && (props.type("autoCounts") == PropertyType::Integer ||
                                                          props.type("autoCounts") == PropertyType::Float);
    autoCounts_ = oneAutoCount ? numberText(props.getFloat("autoCounts")) : props.getString("autoCounts", "1,4,16,64");
    pilotPasses_ = props.getInt32("pilotPasses", 4);
    pilotStep_ = props.getInt32("pilotStep", 4);
    if (c.emitterPaths < 1) props.fail("emitterPaths", "must be at least 1");
    if (connections_ < 1) props.fail("connections", "must be at least 1");
    if (!(c.cacheRatio > 0.0 && c.cacheRatio <= 1.0)) props.fail("cacheRatio", "must lie in (0, 1]");
    if (c.knn < 1 || c.knn > cache::MaxNeighbours)
      props.fail("knn", "must lie between 1 and " + std::to_string(cache::MaxNeighbours));
    if (!(c.uniformShare >= 0.0 && c.uniformShare < 1.0)) props.fail("uniformShare", "must lie in [0, 1)");
    if (c.uniformShare == 0.0)
      logWarning(props.location("uniformShare"),
                 "uniformShare = 0: emitter vertices that every nearby cache record saw as occluded can never be "
                 "connected to, so the image may lose energy (biased)");
    // correlated: eq. 3.7 and 3.8 with one uncorrelated sample per strategy and pass, which is
    // all counts one (eq. 4.1); uncorrelated: the M cached subpaths counted as M independent
    // samples of each strategy s >= 2, t >= 2 (the ordinary balance heuristic's N_i); a number:
    // that count for those strategies (the others count one).
    counts_.lightImage = options_.lightImage;
    if (misCounts_ == "correlated") counts_.innerCount = 1.0;
    else if (misCounts_ == "uncorrelated") counts_.innerCount = double(c.emitterPaths);
    else if (!parseCount(misCounts_, counts_.innerCount))
      props.fail("misCounts", "must be \"correlated\", \"uncorrelated\" or a positive number, not \"" + misCounts_ +
                                  "\"");
    if (autoSelect_) {
      candidates_.push_back(pcbpt::Candidate{false, 1.0});
      std::istringstream list(autoCounts_);
      std::string item;
      while (std::getline(list, item, ',')) {
        double count = 0.0;
        if (!parseCount(item, count))
          props.fail("autoCounts", "must be a comma-separated list of positive numbers, not \"" + autoCounts_ + "\"");
        candidates_.push_back(pcbpt::Candidate{true, count});
      }
      if (candidates_.size() < 2) props.fail("autoCounts", "must name at least one count");
      // With `inner`, autoSelect keeps bdpt's weights (count one): the inner-path image is then
      // the same integral as bdpt's, which is what the inner-path comparisons need.
      if (options_.innerOnly) {
        candidates_ = {pcbpt::Candidate{false, 1.0}, pcbpt::Candidate{true, 1.0}};
        autoCounts_ = "1";
      }
    }
    if (pilotPasses_ < 2) props.fail("pilotPasses", "must be at least 2 (a variance needs two passes)");
    if (pilotStep_ < 1) props.fail("pilotStep", "must be at least 1");
    c.sensorWalk = {options_.sensorVertices(), options_.rrDepth};
    c.emitterWalk = {options_.emitterVertices(), options_.rrDepth};
  }

  void preprocess(const Scene& scene, const Sampler& prototype) override {
    images_.configure(scene.sensor().film(), options_.strategyImageLength(), {"cache", "bdpt"});
    cache_.clear();
    saidWhy_ = false;
    totals_ = Totals{};
    useCache_ = true;
    choice_.clear();
    if (autoSelect_ && options_.maxLength() >= 3) choose(scene, prototype);
  }

  void beginPass(const Scene& scene, uint32_t pass, const Sampler& prototype) override {
    struct PixelClock {  // starts the pass's pixel time when beginPass returns, however it does
      Clock::time_point& start;
      ~PixelClock() { start = Clock::now(); }
    } startPixels{pixelStart_};
    if (options_.maxLength() < 3) {
      // No path of at most two segments has a strategy with s >= 2 and t >= 2.
      sayOnce("paths of at most 2 segments (maxDepth) have no strategy the cache could make");
      return;
    }
    if (!useCache_) return;  // autoSelect chose bdpt's strategies alone
    cache_.build(scene, prototype, pass, settings_);
    const cache::CacheStats& st = cache_.stats();
    ++totals_.builds;
    totals_.records += st.records;
    totals_.poolVertices += st.poolVertices;
    totals_.maxBytes = std::max(totals_.maxBytes, st.bytes);
    totals_.shadowRays += st.shadowRays;
    totals_.emitterSeconds += st.emitterSeconds;
    totals_.sensorSeconds += st.sensorSeconds;
    totals_.cdfSeconds += st.cdfSeconds;
    if (!cache_.usable())
      sayOnce(cache_.stats().records == 0 ? "no sensor vertex t >= 2 that a connection can end at"
                                          : "no cached emitter vertex s >= 2 that a connection can end at");
  }

  void endPass(const Scene&, uint32_t) override {
    totals_.pixelSeconds += std::chrono::duration<double>(Clock::now() - pixelStart_).count();
    ++totals_.passes;
  }

  // Per pass (averages over the passes that built a cache), and the time split of the render.
  std::vector<std::pair<std::string, std::string>> statistics() const override {
    const double builds = double(std::max<uint64_t>(1, totals_.builds));
    auto num = [](double v) {
      std::ostringstream os;
      os << v;
      return os.str();
    };
    std::vector<std::pair<std::string, std::string>> stats;
    if (autoSelect_) {
      stats.push_back({"autoChoice", choice_.empty() ? "none (maxDepth below 3)" : choice_});
      stats.push_back({"autoCandidates", candidateReport_});
      stats.push_back({"autoWorkPerPass", workReport_});
      stats.push_back({"secondsPilot", num(pilotSeconds_)});
    }
    std::vector<std::pair<std::string, std::string>> cacheStats = {
            {"cacheRecordsPerPass", num(double(totals_.records) / builds)},
            {"poolVerticesPerPass", num(double(totals_.poolVertices) / builds)},
            {"cacheMemoryMB", num(double(totals_.maxBytes) / (1024.0 * 1024.0))},
            {"cacheShadowRays", std::to_string(totals_.shadowRays)},
            {"secondsEmitterPaths", num(totals_.emitterSeconds)},
            {"secondsCachePaths", num(totals_.sensorSeconds)},
            {"secondsCdfBuild", num(totals_.cdfSeconds)},
            {"secondsPixels", num(totals_.pixelSeconds)}};
    stats.insert(stats.end(), cacheStats.begin(), cacheStats.end());
    return stats;
  }

  void renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler, SampleSink& sink) const override {
    using namespace bidir;
    PathStorage& store = threadPathStorage();
    Point2 raster;
    const Subpaths paths = traceSubpaths(scene, pixel, sampler, options_, store, raster);
    MisPath mis{store.mis, 0};
    StrategyRecorder recorder(options_, counts_, images_, sink, store.counts);
    const bool cached = useCache_ && cache_.usable();
    recorder.setPart(PartBdpt);
    runStrategies(scene, paths, raster, sampler, options_, cached ? StrategySet::Boundary : StrategySet::All, mis,
                  recorder);
    recorder.setPart(PartCache);
    if (cached) connectThroughCache(scene, paths, raster, sampler, mis, recorder);
    sink.add(raster, recorder.pixelValue());
  }

  std::vector<std::pair<std::string, std::string>> parameters() const override {
    auto p = options_.parameters();
    p.insert(p.end(), {{"emitterPaths", std::to_string(settings_.emitterPaths)},
                       {"connections", std::to_string(connections_)},
                       {"cacheRatio", std::to_string(settings_.cacheRatio)},
                       {"knn", std::to_string(settings_.knn)},
                       {"uniformShare", std::to_string(settings_.uniformShare)},
                       {"recordBsdf", settings_.recordBsdf ? "true" : "false"},
                       {"interpolation", cache::interpolationName(settings_.interpolation)},
                       {"streamShadowRays", settings_.streamShadowRays ? "true" : "false"},
                       {"misCounts", misCounts_},
                       {"autoSelect", autoSelect_ ? "true" : "false"}});
    if (autoSelect_)
      p.insert(p.end(), {{"autoCounts", autoCounts_},
                         {"pilotPasses", std::to_string(pilotPasses_)},
                         {"pilotStep", std::to_string(pilotStep_)}});
    return p;
  }
  std::vector<std::pair<std::string, Image>> extraImages(uint32_t passes) const override {
    return images_.images(passes);
  }
  std::string toString() const override {
    std::ostringstream os;
    os << "pcbpt[" << options_.describe() << ", emitterPaths=" << settings_.emitterPaths
       << ", connections=" << connections_ << ", cacheRatio=" << settings_.cacheRatio << ", knn=" << settings_.knn
       << ", uniformShare=" << settings_.uniformShare << (settings_.recordBsdf ? ", recordBsdf" : "")
       << ", interpolation=" << cache::interpolationName(settings_.interpolation)
       << ", misCounts=" << misCounts_ << (settings_.streamShadowRays ? "" : ", streamShadowRays=false");
    if (autoSelect_)
      os << ", autoSelect, autoCounts=" << autoCounts_ << ", pilotPasses=" << pilotPasses_ << ", pilotStep=" << pilotStep_;
    os << "]";
    return os.str();
  }

 private:
  void sayOnce(const std::string& why) {
    if (saidWhy_) return;
    saidWhy_ = true;
    logInfo("pcbpt: " + why + "; such passes use the bdpt strategies alone, without the importance cache");
  }

  // Algorithm 4.2: K probabilistic connections at every sensor vertex z_{t-1}, t >= 2. The
  // draws of one vertex are made first and their shadow rays, which all end at z_{t-1}, traced
  // together as one Embree stream query (in chunks of up to ConnectionChunk); the random numbers
  // are those of one connection after the other.
  void connectThroughCache(const Scene& scene, const bidir::Subpaths& paths, const Point2& raster, Sampler& sampler,
                           bidir::MisPath& mis, bidir::StrategyRecorder& out, pcbpt::PilotWork* work = nullptr) const {
    const cache::EmitterPool& pool = cache_.pool();
    const int maxLength = options_.maxLength();
    const double norm = 1.0 / (double(connections_) * double(settings_.emitterPaths));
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
    for (int t = 2; t <= paths.nz && t + 1 <= maxLength; ++t) {
      const bidir::PathVertex& C = paths.z[t - 1];
      if (!bidir::canScatterSmoothly(C)) continue;
      const cache::ConnectionMixture q = cache_.mixtureAt(C.p(), cache::arrivalNormal(C), rows, weights);
      for (int first = 0; first < connections_; first += ConnectionChunk) {
        const int chunk = std::min(ConnectionChunk, connections_ - first);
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
          out.record(d.s, t, d.c.value * float(double(d.times) * norm / d.q), mis, raster, false);
        }
      }
    }
  }

  static constexpr int ConnectionChunk = 16;

  static std::string numberText(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

  static bool parseCount(const std::string& text, double& out) {
    std::istringstream is(text);
    double v = 0.0;
    if (!(is >> v) || !(is >> std::ws).eof() || !(v > 0.0) || !std::isfinite(v)) return false;
    out = v;
    return true;
  }

  // The pilot's own sample streams: pass numbers no render reaches (one pass a second would
  // take 68 years to get there), so the pilot is independent of every pass of the image.
  static uint32_t pilotPass(int p) { return 0xFFFFFFFFu - uint32_t(p); }

  // autoSelect: the pilot passes (pilot.h), then the candidate with the least variance x cost.
  void choose(const Scene& scene, const Sampler& prototype) {
    const auto start = Clock::now();
    const Film& film = scene.sensor().film();
    pcbpt::PilotTally tally(film.cropOffset(), film.cropSize(), pilotStep_, candidates_.size());
    const double pixelScale = double(film.cropSize().x) * film.cropSize().y / double(tally.pixelCount());
    const float splatScale = float(double(film.lightImageScale()) * pixelScale);
    const pcbpt::CostModel model;
    std::vector<double> cost(candidates_.size(), 0.0);
    // The work of one full pass, averaged over the pilot passes: boundary rays, bdpt's inner
    // rays and connections, the cache's connection rays, draws and connections, its build's rays,
    // row entries and records.
    double split[9] = {};
    tbb::enumerable_thread_specific<std::unique_ptr<Sampler>> samplers([&] { return prototype.clone(); });
    tbb::enumerable_thread_specific<pcbpt::PilotObserver> observers(
        [&] { return pcbpt::PilotObserver(tally, candidates_, options_, splatScale); });
    for (int p = 0; p < pilotPasses_; ++p) {
      const uint32_t pass = pilotPass(p);
      const Counters before = totalCounters();
      cache_.build(scene, prototype, pass, settings_);
      const Counters after = totalCounters();
      const cache::CacheStats& st = cache_.stats();
      const bool usable = cache_.usable();
      const pcbpt::CostModel& m = model;
      const double buildRays = double(after.rays - before.rays + after.shadowRays - before.shadowRays);
      const double build = m.buildRay * buildRays + m.rowEntry * double(st.records) * double(st.poolVertices);
      pcbpt::PilotWork work;
      tbb::parallel_for(tbb::blocked_range<size_t>(0, tally.pixelCount(), 16), [&](const tbb::blocked_range<size_t>& r) {
        setRenderFloatMode();
        Sampler& sampler = *samplers.local();
        pcbpt::PilotObserver& observer = observers.local();
        for (size_t i = r.begin(); i != r.end(); ++i) {
          sampler.startPixelSample(tally.pixel(i), pass);
          pilotSample(scene, i, tally.pixel(i), sampler, observer, usable, work);
        }
      });
      tally.endPass();
      auto rays = [](const std::atomic<uint64_t>& a) { return double(a.load()); };
      const double boundary = rays(work.boundaryRays);
      const double bdptInner = m.connectionRay * rays(work.innerRays);
      const double cached = m.connectionRay * rays(work.cacheRays) + m.draw * rays(work.cacheDraws);
      const double parts[9] = {pixelScale * rays(work.boundaryRays),     pixelScale * rays(work.innerRays),
                               pixelScale * rays(work.innerConnections), pixelScale * rays(work.cacheRays),
                               pixelScale * rays(work.cacheDraws),       pixelScale * rays(work.cacheConnections),
                               buildRays,
                               double(st.records) * double(st.poolVertices), double(st.records)};
      for (int k = 0; k < 9; ++k) split[k] += parts[k] / double(pilotPasses_);
      for (size_t c = 0; c < candidates_.size(); ++c)
        cost[c] += candidates_[c].cache && usable ? pixelScale * (boundary + cached) + build
                                                  : pixelScale * (boundary + bdptInner);
    }
    cache_.clear();
    // The least variance x cost; the candidates' order (bdpt first) settles ties.
    size_t best = 0;
    double bestEfficiency = 0.0;
    std::ostringstream report;
    for (size_t c = 0; c < candidates_.size(); ++c) {
      const double mean = tally.mean(c);
      const double relVariance = mean > 0.0 ? tally.variance(c) / (mean * mean) : 0.0;
      const double passCost = cost[c] / double(pilotPasses_);
      const double efficiency = relVariance * passCost;
      if (c == 0 || efficiency < bestEfficiency) {
        best = c;
        bestEfficiency = efficiency;
      }
      report << (c ? "; " : "") << candidates_[c].label() << ": V " << relVariance << ", cost " << passCost;
    }
    const pcbpt::Candidate& chosen = candidates_[best];
    useCache_ = chosen.cache;
    counts_.innerCount = chosen.cache ? chosen.innerCount : 1.0;
    choice_ = chosen.label();
    candidateReport_ = report.str();
    std::ostringstream w;
    w << "boundary rays " << split[0] << ", bdpt inner rays " << split[1] << ", bdpt inner connections " << split[2]
      << ", cache connection rays " << split[3] << ", draws " << split[4] << ", cache connections " << split[5]
      << ", cache build rays " << split[6] << ", row entries " << split[7] << ", records " << split[8];
    workReport_ = w.str();
    pilotSeconds_ = std::chrono::duration<double>(Clock::now() - start).count();
    logInfo("pcbpt: autoSelect chose " + choice_ + " (" + std::to_string(pilotPasses_) + " pilot passes over " +
            std::to_string(tally.pixelCount()) + " pixels; " + candidateReport_ + ")");
    if (tally.clamped() > 0) logInfo("pcbpt: " + std::to_string(tally.clamped()) + " pilot values clamped");
  }

  // One pilot pixel sample: the pixel's own subpaths, bdpt's strategies (the boundary ones, then
  // the inner ones) and the cache's connections, each phase's rays counted; what every candidate
  // would have made of them goes to the tally through the observer.
  void pilotSample(const Scene& scene, size_t index, const Vec2i& pixel, Sampler& sampler,
                   pcbpt::PilotObserver& observer, bool usable, pcbpt::PilotWork& work) const {
    using namespace bidir;
    PathStorage& store = threadPathStorage();
    Counters& counters = threadCounters();
    auto raysNow = [&] { return counters.rays + counters.shadowRays; };
    uint64_t mark = raysNow();
    Point2 raster;
    const Subpaths paths = traceSubpaths(scene, pixel, sampler, options_, store, raster);
    MisPath mis{store.mis, 0};
    ImageBlock noBlock;
    SplatList splats;  // the observer reads the splats; nothing reaches a film
    SampleSink sink(noBlock, splats, counters, 1.f);
    StrategyRecorder recorder(options_, StrategyCounts{options_.lightImage, 1.0}, noImages_, sink, store.counts);
    recorder.setObserver(&observer);
    observer.begin(index, pcbpt::PilotObserver::Phase::Boundary, usable);
    runStrategies(scene, paths, raster, sampler, options_, StrategySet::Boundary, mis, recorder);
    work.boundaryRays.fetch_add(raysNow() - mark, std::memory_order_relaxed);
    mark = raysNow();
    observer.setPhase(pcbpt::PilotObserver::Phase::BdptInner);
    runStrategies(scene, paths, raster, sampler, options_, StrategySet::Inner, mis, recorder);
    work.innerRays.fetch_add(raysNow() - mark, std::memory_order_relaxed);
    uint64_t innerConnections = 0;
    for (int t = 2; t <= paths.nz; ++t)
      if (paths.z[t - 1].kind == VertexKind::Surface)
        innerConnections += uint64_t(std::max(0, std::min(paths.ny, options_.maxLength() - t + 1) - 1));
    work.innerConnections.fetch_add(innerConnections, std::memory_order_relaxed);
    if (!usable) return;
    mark = raysNow();
    observer.setPhase(pcbpt::PilotObserver::Phase::Cache);
    connectThroughCache(scene, paths, raster, sampler, mis, recorder, &work);
    work.cacheRays.fetch_add(raysNow() - mark, std::memory_order_relaxed);
  }

  // The two part images of `strategies`: samples of the cache's connections, and of the
  // strategies bdpt makes the same way (all of them in a pass without a cache).
  static constexpr int PartCache = 0, PartBdpt = 1;

  bidir::BidirOptions options_;
  cache::CacheSettings settings_;
  int connections_ = 10;
  std::string misCounts_;
  bidir::StrategyCounts counts_;
  bidir::StrategyImages images_, noImages_;
  // autoSelect (pilot.h): the candidates (bdpt first), the pilot's size, what it chose.
  bool autoSelect_ = false;
  std::string autoCounts_;
  int pilotPasses_ = 4, pilotStep_ = 4;
  std::vector<pcbpt::Candidate> candidates_;
  bool useCache_ = true;
  std::string choice_, candidateReport_, workReport_;
  double pilotSeconds_ = 0.0;
  cache::ImportanceCache cache_;
  bool saidWhy_ = false;

  using Clock = std::chrono::steady_clock;
  struct Totals {
    uint64_t passes = 0, builds = 0, records = 0, poolVertices = 0, shadowRays = 0;
    size_t maxBytes = 0;
    double emitterSeconds = 0, sensorSeconds = 0, cdfSeconds = 0, pixelSeconds = 0;
  } totals_;
  Clock::time_point pixelStart_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(integrator, "pcbpt", lp::ProbabilisticConnections,
                 "Probabilistic connections for bidirectional path tracing (Popov et al. 2015): the bdpt strategies "
                 "with s < 2 or t < 2, and K connections per sensor vertex to cached emitter vertices drawn from an "
                 "importance cache.\n" LP_BIDIR_OPTIONS_DOC "\n"
                 "- emitterPaths (integer, 100): M, emitter subpaths cached per pass\n"
                 "- connections (integer, 10): K, probabilistic connections per sensor vertex\n"
                 "- cacheRatio (float, 0.04): importance-cache sensor paths per pass, as a share of the rendered pixels\n"
                 "- knn (integer, 6): nearest cache records whose distributions a query mixes\n"
                 "- uniformShare (float, 0.25): defensive uniform share of the connection distribution (0: biased, warned)\n"
                 "- recordBsdf (boolean, false): include the record's own BSDF in its distribution\n"
                 "- interpolation (string, equal): weights of the knn records of a query: equal (thesis), distance "
                 "(1 - d^2 / 2 d_max^2) or normal (max(0, n . n_k))\n"
                 "- streamShadowRays (boolean, true): trace a record's visibility rays as one Embree stream query\n"
                 "- misCounts (string, correlated): MIS count of the strategies s >= 2, t >= 2: correlated (one, thesis "
                 "eq. 3.7, 3.8), uncorrelated (M) or a positive number\n"
                 "- autoSelect (boolean, false): pilot passes choose the most efficient of bdpt's strategies alone and the "
                 "cache with each count of autoCounts (least variance x cost)\n"
                 "- autoCounts (string, 1,4,16,64): the counts autoSelect tries\n"
                 "- pilotPasses (integer, 4): autoSelect's pilot passes (at least 2; thrown away)\n"
                 "- pilotStep (integer, 4): the pilot renders every pilotStep-th pixel in x and y")
