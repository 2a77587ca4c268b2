// `pcbpt`: Probabilistic Connections for Bidirectional Path Tracing (Popov, Ramamoorthi, Durand,
// Drettakis, EGSR 2015), as the thesis's Algorithms 4.1 and 4.2 put it: per pass an importance
// cache (core/cache); per pixel sample the strategies with s < 2 or t < 2 exactly as bdpt makes
// them, with the pixel's own emitter subpath, and for every sensor vertex with t >= 2, K
// connections to cached emitter vertices drawn from the cache's interpolated distribution q,
// each adding w * f / (K * M * q(j) * p) (thesis, eq. 3.4). MIS: the modified balance heuristic
// (eq. 3.7, 3.8) through per-strategy sample counts; the weights ignore q (thesis, sec. 3.3).
#include "cache_connections.h"
#include "pilot.h"
#include "core/bidir/path_storage.h"
#include "core/bidir/strategies.h"
#include "core/cache/importance_cache.h"
#include "core/integrator/integrator.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include "core/scene/scene.h"
#include <algorithm>
#include <chrono>
#include <cmath>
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
    recordLookup_ = props.getString("recordLookup", "grid");
    if (recordLookup_ == "grid") c.gridCellsPerRecord = 8.0;
    else if (recordLookup_ != "kdtree")
      props.fail("recordLookup", "must be \"kdtree\" or \"grid\", not \"" + recordLookup_ + "\"");
    cacheDirect_ = props.getBool("cacheDirect", false);
    plainDirect_ = props.getBool("plainDirect", true);
    autoDirect_ = props.getBool("autoDirect", false);
    directRatio_ = double(props.getFloat("directCacheRatio", 0.0025f));
    if (!(directRatio_ > 0.0 && directRatio_ <= 1.0)) props.fail("directCacheRatio", "must lie in (0, 1]");
    c.innerVertices = props.getBool("cacheInner", true);
    if (!cacheDirect_ && !plainDirect_) props.fail("plainDirect", "false needs cacheDirect = true (s = 1 would have no technique)");
    if (!cacheDirect_ && !c.innerVertices) props.fail("cacheInner", "false needs cacheDirect = true (the cache would make nothing)");
    directCountText_ = numberOrString(props, "directCount", "1");
    if (!parseCount(directCountText_, directCount_))
      props.fail("directCount", "must be a number in [0.001, 10000], not \"" + directCountText_ + "\"");
    if (cacheDirect_ && options_.innerOnly) {
      // The inner-path image must stay bdpt's integral, which a second technique of s = 1
      // would change (its count enters every weight of the path).
      logWarning(props.location("cacheDirect"), "cacheDirect is ignored with inner = true");
      cacheDirect_ = false;
      plainDirect_ = true;
      c.innerVertices = true;
    }
    if (options_.innerOnly) autoDirect_ = false;  // likewise
    c.emitterVertices = cacheDirect_;
    counts_.cachedDirect = cacheDirect_ ? directCount_ : 0.0;
    counts_.plainDirect = plainDirect_ ? 1.0 : 0.0;
    misCounts_ = numberOrString(props, "misCounts", "correlated");
    autoSelect_ = props.getBool("autoSelect", true);
    autoCounts_ = numberOrString(props, "autoCounts", "1,4,16,64");
    autoCacheRatios_ = numberOrString(props, "autoCacheRatios", "0.01");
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
      props.fail("misCounts", "must be \"correlated\", \"uncorrelated\" or a number in [0.001, 10000], not \"" +
                                  misCounts_ + "\"");
    // The lists are checked whether autoSelect is on or not: a bad value is never silently kept.
    std::vector<double> counts, ratios{c.cacheRatio}, more;
    if (!parseList(autoCounts_, counts))
      props.fail("autoCounts", "must be a comma-separated list of numbers in [0.001, 10000], not \"" + autoCounts_ + "\"");
    if (!parseList(autoCacheRatios_, more, 1.0))
      props.fail("autoCacheRatios", "must be a comma-separated list of numbers in (0, 1], not \"" + autoCacheRatios_ +
                                        "\"");
    for (double r : more) {
      r = double(float(r));  // as cacheRatio itself is read (a float), so that equal ratios are one
      if (std::find(ratios.begin(), ratios.end(), r) == ratios.end()) ratios.push_back(r);
    }
    if (autoSelect_) {
      // Every count of autoCounts with each ratio of {cacheRatio} and autoCacheRatios.
      // With `inner`, autoSelect keeps bdpt's weights (count one): the inner-path image is then
      // the same integral as bdpt's, which is what the inner-path comparisons need.
      if (options_.innerOnly) {
        counts = {1.0};
        autoCounts_ = "1";
      }
      // With cacheDirect, each such cache also makes its technique of s = 1; with cacheInner
      // false the candidates are the cache of emitter points alone (the inner paths bdpt's) at
      // each ratio; autoDirect adds that cache at directCacheRatio with K = 1 instead of NEE.
      candidates_.push_back(pcbpt::Candidate{false, 1.0, c.cacheRatio});
      for (double r : ratios) {
        if (!c.innerVertices) {
          candidates_.push_back(pcbpt::Candidate{true, 1.0, r, counts_.cachedDirect, false, plainDirect_});
          continue;
        }
        for (double count : counts)
          candidates_.push_back(pcbpt::Candidate{true, count, r, counts_.cachedDirect, true, plainDirect_});
      }
      if (autoDirect_)
        candidates_.push_back(pcbpt::Candidate{true, 1.0, directRatio_, 1.0, false, false, 1});
    }
    if (pilotPasses_ < 2) props.fail("pilotPasses", "must be at least 2 (a variance needs two passes)");
    if (pilotStep_ < 1) props.fail("pilotStep", "must be at least 1");
    c.sensorWalk = {options_.sensorVertices(), options_.rrDepth};
    c.emitterWalk = {options_.emitterVertices(), options_.rrDepth};
    configuredSettings_ = settings_;
    configuredCounts_ = counts_;
  }

  void preprocess(const Scene& scene, const Sampler& prototype) override {
    images_.configure(scene.sensor().film(), options_.strategyImageLength(), {"cache", "bdpt"});
    cache_.clear();
    saidWhy_ = false;
    totals_ = Totals{};
    useCache_ = true;
    counts_ = configuredCounts_;
    settings_ = configuredSettings_;
    chosenConnections_ = connections_;
    choice_.clear();
    if (autoSelect_ && options_.maxLength() >= shortestCachedPath()) choose(scene, prototype);
  }

  void beginPass(const Scene& scene, uint32_t pass, const Sampler& prototype) override {
    struct PixelClock {  // starts the pass's pixel time when beginPass returns, however it does
      Clock::time_point& start;
      ~PixelClock() { start = Clock::now(); }
    } startPixels{pixelStart_};
    if (options_.maxLength() < shortestCachedPath()) {
      // No path of at most two segments has a strategy with s >= 2 and t >= 2 (nor one of one
      // segment a cached technique of s = 1, t >= 2).
      sayOnce("paths of at most " + std::to_string(options_.maxLength()) +
              " segments (maxDepth) have no strategy the cache could make");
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
                                          : "no cached emitter vertex that a connection can end at");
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
      stats.push_back({"autoChoice", choice_.empty() ? "none (maxDepth too small for the cache)" : choice_});
      stats.push_back({"autoCandidates", candidateReport_});
      stats.push_back({"autoWorkPerPass", workReport_});
      stats.push_back({"secondsPilot", num(pilotSeconds_)});
      stats.push_back({"pilotPassesMade", std::to_string(pilotPassesMade_)});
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
    const bool cached = useCache_ && cache_.usable();
    // A pass without a usable cache has no cached technique of s = 1: next-event estimation
    // then takes all of s = 1's weight.
    StrategyCounts counts = counts_;
    if (!cached) {
      counts.cachedDirect = 0.0;
      counts.plainDirect = 1.0;
    }
    StrategyRecorder recorder(options_, counts, images_, sink, store.counts);
    recorder.setPart(PartBdpt);
    // With cacheInner = false the cache makes s = 1 alone and the inner paths are bdpt's.
    const bool cacheMakesInner = cached && settings_.innerVertices;
    runStrategies(scene, paths, raster, sampler, options_, cacheMakesInner ? StrategySet::Boundary : StrategySet::All,
                  mis, recorder, counts.plainDirect > 0.0);
    recorder.setPart(PartCache);
    if (cached) connector().connect(scene, paths, raster, sampler, mis, recorder);
    sink.add(raster, recorder.pixelValue());
  }

  std::vector<std::pair<std::string, std::string>> parameters() const override {
    auto p = options_.parameters();
    p.insert(p.end(), {{"emitterPaths", std::to_string(settings_.emitterPaths)},
                       {"connections", std::to_string(connections_)},
                       {"cacheRatio", std::to_string(configuredSettings_.cacheRatio)},
                       {"knn", std::to_string(settings_.knn)},
                       {"uniformShare", std::to_string(settings_.uniformShare)},
                       {"recordBsdf", settings_.recordBsdf ? "true" : "false"},
                       {"interpolation", cache::interpolationName(settings_.interpolation)},
                       {"streamShadowRays", settings_.streamShadowRays ? "true" : "false"},
                       {"misCounts", misCounts_},
                       {"cacheDirect", cacheDirect_ ? "true" : "false"},
                       {"directCount", directCountText_},
                       {"plainDirect", plainDirect_ ? "true" : "false"},
                       {"recordLookup", recordLookup_},
                       {"cacheInner", configuredSettings_.innerVertices ? "true" : "false"},
                       {"autoSelect", autoSelect_ ? "true" : "false"}});
    if (autoSelect_)
      p.insert(p.end(), {{"autoCounts", autoCounts_},
                         {"autoDirect", autoDirect_ ? "true" : "false"},
                         {"directCacheRatio", std::to_string(directRatio_)},
                         {"autoCacheRatios", autoCacheRatios_},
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
       << ", connections=" << connections_ << ", cacheRatio=" << configuredSettings_.cacheRatio << ", knn=" << settings_.knn
       << ", uniformShare=" << settings_.uniformShare << (settings_.recordBsdf ? ", recordBsdf" : "")
       << ", interpolation=" << cache::interpolationName(settings_.interpolation)
       << ", misCounts=" << misCounts_ << (settings_.streamShadowRays ? "" : ", streamShadowRays=false");
    if (recordLookup_ != "grid") os << ", recordLookup=" << recordLookup_;
    if (cacheDirect_)
      os << ", cacheDirect, directCount=" << directCountText_ << (plainDirect_ ? "" : ", plainDirect=false")
         << (settings_.innerVertices ? "" : ", cacheInner=false");
    if (autoSelect_)
      os << ", autoSelect, autoCounts=" << autoCounts_ << ", autoCacheRatios=" << autoCacheRatios_ << ", pilotPasses=" << pilotPasses_ << ", pilotStep=" << pilotStep_;
    os << "]";
    return os.str();
  }

 private:
  // The shortest path (in segments) with a strategy the cache makes: s = 2, t = 2, or with
  // cacheDirect s = 1, t = 2.
  int shortestCachedPath() const { return cacheDirect_ ? 2 : 3; }

  void sayOnce(const std::string& why) {
    if (saidWhy_) return;
    saidWhy_ = true;
    logInfo("pcbpt: " + why + "; such passes use the bdpt strategies alone, without the importance cache");
  }


  // A parameter that is text but may be a single number, which comes as <integer> or <float>
  // (-P misCounts=16 makes an integer): its text either way.
  static std::string numberOrString(const Properties& props, const std::string& name, const std::string& def) {
    const bool number = props.has(name) && (props.type(name) == PropertyType::Integer ||
                                            props.type(name) == PropertyType::Float);
    return number ? numberText(props.getFloat(name)) : props.getString(name, def);
  }

  static std::string numberText(double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
  }

  // A comma-separated list, at least one: counts (parseCount), or with `ratioMax` numbers in
  // (0, ratioMax].
  static bool parseList(const std::string& text, std::vector<double>& out, double ratioMax = 0.0) {
    std::istringstream list(text);
    std::string item;
    out.clear();
    while (std::getline(list, item, ',')) {
      double v = 0.0;
      if (ratioMax > 0.0 ? !parseRatio(item, ratioMax, v) : !parseCount(item, v)) return false;
      out.push_back(v);
    }
    return !out.empty() && text.back() != ',';
  }

  static bool parseRatio(const std::string& text, double max, double& out) {
    std::istringstream is(text);
    double v = 0.0;
    if (!(is >> v) || !(is >> std::ws).eof() || !(v > 0.0 && v <= max)) return false;
    out = v;
    return true;
  }

  static bool parseCount(const std::string& text, double& out) {
    std::istringstream is(text);
    double v = 0.0;
    // Bounded so that count x density ratio stays far from overflow (and its square, under the
    // power heuristic, from underflow) in the MIS sweep.
    if (!(is >> v) || !(is >> std::ws).eof() || !(v >= 1e-3 && v <= 1e4)) return false;
    out = v;
    return true;
  }

  // autoSelect: the pilot passes (pilot.h), then the candidate with the least variance x cost.
  void choose(const Scene& scene, const Sampler& prototype) {
    const auto start = Clock::now();
    const pcbpt::PilotOutcome outcome = pcbpt::runPilot(
        scene, prototype, pcbpt::PilotSetup{options_, settings_, connections_, candidates_, pilotPasses_, pilotStep_});
    const pcbpt::Candidate& chosen = candidates_[outcome.chosen];
    useCache_ = chosen.cache;
    counts_.innerCount = chosen.cache ? chosen.innerCount : 1.0;
    if (chosen.cache) {
      settings_.cacheRatio = chosen.cacheRatio;
      settings_.emitterVertices = chosen.cachedDirect > 0.0;
      settings_.innerVertices = chosen.cacheInner;
      counts_.cachedDirect = chosen.cachedDirect;
      counts_.plainDirect = chosen.plainDirect ? 1.0 : 0.0;
      if (chosen.connections > 0) chosenConnections_ = chosen.connections;
    }
    choice_ = chosen.label();
    candidateReport_ = outcome.candidates;
    workReport_ = outcome.work;
    pilotSeconds_ = std::chrono::duration<double>(Clock::now() - start).count();
    pilotPassesMade_ = outcome.passes;
    logInfo("pcbpt: autoSelect chose " + choice_ + " (" + std::to_string(outcome.passes) + " pilot passes over " +
            std::to_string(outcome.pixels) + " pixels; " + candidateReport_ + ")");
    if (outcome.clamped > 0) logInfo("pcbpt: " + std::to_string(outcome.clamped) + " pilot values clamped");
  }

  pcbpt::CacheConnections connector() const {
    return pcbpt::CacheConnections{cache_, options_, chosenConnections_, settings_.emitterPaths,
                                   settings_.emitterVertices};
  }
  // The two part images of `strategies`: samples of the cache's connections, and of the
  // strategies bdpt makes the same way (all of them in a pass without a cache).
  static constexpr int PartCache = 0, PartBdpt = 1;

  bidir::BidirOptions options_;
  cache::CacheSettings settings_;
  int connections_ = 10;
  std::string misCounts_;
  bool cacheDirect_ = false, plainDirect_ = true;
  bool autoDirect_ = false;  // autoSelect also tries the cache for next-event estimation alone
  double directRatio_ = 0.0025;  // its cache ratio (one connection a vertex, no plain next-event estimation)
  int chosenConnections_ = 10;   // K as autoSelect chose it
  std::string recordLookup_;
  std::string directCountText_;
  double directCount_ = 1.0;
  bidir::StrategyCounts counts_;
  bidir::StrategyImages images_;
  // autoSelect (pilot.h): the candidates (bdpt first), the pilot's size, what it chose.
  bool autoSelect_ = false;
  std::string autoCounts_, autoCacheRatios_;
  // The settings and counts as configured, before autoSelect's choice (restored for each render).
  cache::CacheSettings configuredSettings_;
  bidir::StrategyCounts configuredCounts_;
  int pilotPasses_ = 4, pilotStep_ = 4;
  std::vector<pcbpt::Candidate> candidates_;
  bool useCache_ = true;
  std::string choice_, candidateReport_, workReport_;
  double pilotSeconds_ = 0.0;
  int pilotPassesMade_ = 0;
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
                 "- recordLookup (string, grid): how a query finds its knn records: grid (those nearest the centre of its "
                 "lookup-grid cell, found once a pass: about 8 cells a record) or kdtree (the thesis: its own nearest)\n"
                 "- misCounts (string, correlated): MIS count of the strategies s >= 2, t >= 2: correlated (one, thesis "
                 "eq. 3.7, 3.8), uncorrelated (M) or a positive number\n"
                 "- cacheDirect (boolean, false): cache-guided next-event estimation: the cached subpaths' emitter points "
                 "and directions join the pool, and a draw of one is a technique of s = 1 beside next-event estimation\n"
                 "- directCount (float, 1): MIS count of that technique (next-event estimation counts one)\n"
                 "- plainDirect (boolean, true): with cacheDirect, also next-event estimation to the emitters the cache "
                 "joins (false: the cache's draws alone make their s = 1)\n"
                 "- cacheInner (boolean, true): the cache makes the strategies s >= 2, t >= 2 (false, with cacheDirect: "
                 "it holds emitter points only, and those paths are bdpt's)\n"
                 "- autoSelect (boolean, true): pilot passes choose the most efficient of bdpt's strategies alone and the "
                 "cache with each count of autoCounts (least variance x cost)\n"
                 "- autoCounts (string, 1,4,16,64): the counts autoSelect tries\n"
                 "- autoCacheRatios (string, 0.01): cache ratios autoSelect tries besides cacheRatio\n"
                 "- autoDirect (boolean, false): autoSelect also tries the cache for next-event estimation alone (emitter "
                 "points only, one draw a vertex instead of next-event estimation, the inner paths bdpt's)\n"
                 "- directCacheRatio (float, 0.0025): that candidate's cache ratio\n"
                 "- pilotPasses (integer, 4): autoSelect's pilot passes (at least 2; thrown away)\n"
                 "- pilotStep (integer, 4): the pilot renders every pilotStep-th pixel in x and y")
