// `pcbpt`: Probabilistic Connections for Bidirectional Path Tracing (Popov, Ramamoorthi, Durand,
// Drettakis, EGSR 2015), as the thesis's Algorithms 4.1 and 4.2 put it: per pass an importance
// cache (core/cache); per pixel sample the strategies with s < 2 or t < 2 exactly as bdpt makes
// them, with the pixel's own emitter subpath, and for every sensor vertex with t >= 2, K
// connections to cached emitter vertices drawn from the cache's interpolated distribution q,
// each adding w * f / (K * M * q(j) * p) (thesis, eq. 3.4). MIS: the modified balance heuristic
// (eq. 3.7, 3.8) through per-strategy sample counts; the weights ignore q (thesis, sec. 3.3).
#include "core/bidir/path_storage.h"
#include "core/bidir/strategies.h"
#include "core/cache/importance_cache.h"
#include "core/integrator/integrator.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include "core/scene/scene.h"
#include <algorithm>
#include <chrono>
#include <sstream>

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
    misCounts_ = props.getString("misCounts", "correlated");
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
    // samples of each strategy s >= 2, t >= 2 (the ordinary balance heuristic's N_i).
    if (misCounts_ != "correlated" && misCounts_ != "uncorrelated")
      props.fail("misCounts", "must be \"correlated\" or \"uncorrelated\", not \"" + misCounts_ + "\"");
    counts_.lightImage = options_.lightImage;
    counts_.innerCount = misCounts_ == "uncorrelated" ? double(c.emitterPaths) : 1.0;
    c.sensorWalk = {options_.sensorVertices(), options_.rrDepth};
    c.emitterWalk = {options_.emitterVertices(), options_.rrDepth};
  }

  void preprocess(const Scene& scene, const Sampler&) override {
    images_.configure(scene.sensor().film(), options_.strategyImageLength(), {"cache", "bdpt"});
    cache_.clear();
    saidWhy_ = false;
    totals_ = Totals{};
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
    return {{"cacheRecordsPerPass", num(double(totals_.records) / builds)},
            {"poolVerticesPerPass", num(double(totals_.poolVertices) / builds)},
            {"cacheMemoryMB", num(double(totals_.maxBytes) / (1024.0 * 1024.0))},
            {"cacheShadowRays", std::to_string(totals_.shadowRays)},
            {"secondsEmitterPaths", num(totals_.emitterSeconds)},
            {"secondsCachePaths", num(totals_.sensorSeconds)},
            {"secondsCdfBuild", num(totals_.cdfSeconds)},
            {"secondsPixels", num(totals_.pixelSeconds)}};
  }

  void renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler, SampleSink& sink) const override {
    using namespace bidir;
    PathStorage& store = threadPathStorage();
    Point2 raster;
    const Subpaths paths = traceSubpaths(scene, pixel, sampler, options_, store, raster);
    MisPath mis{store.mis, 0};
    StrategyRecorder recorder(options_, counts_, images_, sink, store.counts);
    const bool cached = cache_.usable();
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
                       {"misCounts", misCounts_}});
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
       << ", misCounts=" << misCounts_ << "]";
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
                           bidir::MisPath& mis, bidir::StrategyRecorder& out) const {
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

  // The two part images of `strategies`: samples of the cache's connections, and of the
  // strategies bdpt makes the same way (all of them in a pass without a cache).
  static constexpr int PartCache = 0, PartBdpt = 1;

  bidir::BidirOptions options_;
  cache::CacheSettings settings_;
  int connections_ = 10;
  std::string misCounts_;
  bidir::StrategyCounts counts_;
  bidir::StrategyImages images_;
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
                 "- misCounts (string, correlated): correlated (thesis eq. 3.7, 3.8) or uncorrelated (M samples)")
