// pcbpt's automatic mode (`autoSelect`): a few pilot passes over a sparse grid of pixels measure,
// for each candidate setting, the variance of one pass and what one pass costs, and the render
// then uses the candidate with the least variance x cost. This follows Grittmann, Yazici,
// Georgiev and Slusallek, "Efficiency-aware multiple importance sampling for bidirectional
// rendering algorithms" (ACM TOG 41(4), 2022), who choose a bidirectional method's sample counts
// from a pilot's variance and cost; here the candidates are the MIS count of the cache's
// strategies (thesis eq. 3.7, 3.8 with c_i other than one) and no cache at all (bdpt's
// strategies alone), so that pcbpt falls back to bdpt where the cache cannot pay.
//
// Every candidate is measured on the same pilot paths: a candidate changes only which samples
// count and their MIS weights, never what is traced, so one pilot pixel sample yields an
// estimate for each candidate at once (mis.h, MisTerms). The pilot passes use random streams of
// their own and are discarded, so the choice is independent of every pass of the image, and each
// of those passes is unbiased whichever candidate was chosen.
#pragma once
#include "cache_connections.h"
#include "core/bidir/mis.h"
#include "core/bidir/strategies.h"
#include "core/cache/importance_cache.h"
#include "core/math/vec.h"
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lp {
namespace pcbpt {

struct Candidate {
  bool cache = true;       // false: the bdpt strategies alone, no importance cache
  double innerCount = 1.0; // with the cache: c of the strategies s >= 2, t >= 2
  double cacheRatio = 0.04;  // with the cache: its sensor paths per pass over the rendered pixels
  double cachedDirect = 0.0; // with the cache: the count of its technique of s = 1 (cacheDirect; 0: none)
  bool cacheInner = true;    // the cache makes s >= 2, t >= 2 (false: only s = 1, the inner paths are bdpt's)
  bool plainDirect = true;   // next-event estimation also to the emitters the cache joins
  int connections = 0;       // K of this candidate (0: the integrator's)
  std::string label() const;
  // The counts this candidate renders with.
  bidir::StrategyCounts counts(bool lightImage) const;
};

// What a candidate's cache holds: one cache is built per distinct kind and pilot pass.
// (K is part of it: the pilot's connections are made per kind.)
struct CacheKind {
  double ratio = 0.04;
  bool emitterVertices = false, innerVertices = true;
  int connections = 0;
  bool operator==(const CacheKind& o) const {
    return ratio == o.ratio && emitterVertices == o.emitterVertices && innerVertices == o.innerVertices &&
           connections == o.connections;
  }
};
inline CacheKind kindOf(const Candidate& c) {
  return CacheKind{c.cacheRatio, c.cachedDirect > 0.0, c.cacheInner, c.connections};
}

// What one pilot pass traced and computed, per phase (ray counts from the thread counters).
struct PilotWork {
  std::atomic<uint64_t> boundaryRays{0};      // walks, emitter hits, next-event estimation, light tracing
  std::atomic<uint64_t> innerRays{0};         // bdpt's connections s >= 2, t >= 2
  std::atomic<uint64_t> innerConnections{0};
  std::atomic<uint64_t> cacheRays{0};         // the cache's connections
  std::atomic<uint64_t> cacheDraws{0};
  std::atomic<uint64_t> cacheConnections{0};  // distinct pool vertices connected to
};

// The cost of one full pass in units of one boundary ray (a ray of the walks, emitter hits,
// next-event estimation or light tracing, with the work around it), as a model of counts and
// not a clock, so that the choice is the same on every run, machine and thread count. The
// weights are fitted to the pcbpt / bdpt pass-time ratios of the eight bench files
// (docs/pcbpt.md, "Automatic selection": predicted ratios within 12% of the measured ones).
struct CostModel {
  double connectionRay = 1.5;  // a shadow ray of a connection s >= 2, t >= 2, with its BSDFs and MIS sweep
  double draw = 0.2;           // one draw from a query's mixture (the lazy search)
  double buildRay = 0.7;       // a ray of the cache's build (its walks and visibility rays)
  double rowEntry = 0.2;       // one (record, pool vertex) pair of the cache's rows
};

// Sums of one pilot pass per pilot pixel and candidate, and the moments over the passes, kept
// apart for the pixel's own samples and for the light-tracing splats that land in it: the pilot
// traces the emitter subpaths of its pixels only, 1 / pixelsPerPilotPixel of a pass's, each
// splat weighted up by that factor, so their variance is that factor too high and is divided
// by it (the two parts come from different subpaths, so their covariance is left out).
class PilotTally {
 public:
  PilotTally(const Vec2i& cropOffset, const Vec2i& cropSize, int step, size_t candidates);
  // The crop's pixels over the pilot's: what each pilot pixel stands for.
  double pixelsPerPilotPixel() const { return double(size_.x) * double(size_.y) / double(pixels_.size()); }
  // The pilot pixels: every step-th pixel of the crop in x and y, starting half a step in.
  size_t pixelCount() const { return pixels_.size(); }
  const Vec2i& pixel(size_t i) const { return pixels_[i]; }
  // The pilot pixel a film position falls in, or -1.
  long indexOf(const Point2& raster) const;
  // Thread-safe. Fixed point: integer sums are the same whatever order threads add in.
  // `splat`: a light-tracing sample, already weighted up by pixelsPerPilotPixel.
  void add(size_t pixel, size_t candidate, double luminance, bool splat = false);
  // Folds the pass's sums into the moments and clears them; counts the passes.
  void endPass();
  // Mean over the pilot pixels of the sample variance of one pass's luminance (the passes are
  // independent: each has its own cache), the splats' part divided by pixelsPerPilotPixel; 0
  // with fewer than two passes.
  double variance(size_t candidate) const;
  // Mean luminance over pixels and passes.
  double mean(size_t candidate) const;
  // Values beyond the fixed-point range, clamped (counted; none is expected).
  uint64_t clamped() const { return clamped_.load(); }

 private:
  Vec2i offset_, size_, start_;
  int step_, columns_ = 0;
  size_t candidates_;
  std::vector<Vec2i> pixels_;
  std::unique_ptr<std::atomic<int64_t>[]> sums_;  // per pixel and candidate: own samples, splats
  std::vector<double> first_, second_;
  int passes_ = 0;
  std::atomic<uint64_t> clamped_{0};
};

// Sees the samples of one pilot pixel sample (set by begin) and adds each candidate's weighted
// luminance to the tally. One per thread.
class PilotObserver final : public bidir::StrategyObserver {
 public:
  enum class Phase { Boundary, BdptInner, Cache };
  // The cache phase of the cache of this kind (an index into the pilot's kinds; the candidates
  // of the others skip it).
  void setCacheKind(size_t kind) { kind_ = kind; }
  // `kinds`: per candidate, the index of its cache's kind (unused for bdpt's).
  PilotObserver(PilotTally& tally, const std::vector<Candidate>& candidates, const std::vector<size_t>& kinds,
                const bidir::BidirOptions& options, float splatScale);
  // `usable`: per cache kind of the pass, whether its cache can make connections (a pass whose
  // cache cannot renders with bdpt's strategies).
  using Usable = std::vector<bool>;
  void begin(size_t pixel, Phase phase, const Usable* usable) {
    pixel_ = pixel;
    phase_ = phase;
    usable_ = usable;
  }
  void setPhase(Phase phase) { phase_ = phase; }
  void observeAt(int s, int t, const Spectrum& value, const bidir::MisPath& mis, double weight, const Point2& raster,
                 bool splat, bool cached) override;

 private:
  PilotTally& tally_;
  const std::vector<Candidate>& candidates_;
  const std::vector<size_t>& kinds_;
  const bidir::BidirOptions& options_;
  float splatScale_;
  size_t pixel_ = 0;
  Phase phase_ = Phase::Boundary;
  const Usable* usable_ = nullptr;
  size_t kind_ = 0;
  bool usable(size_t kind) const { return usable_ && kind < usable_->size() && (*usable_)[kind]; }
  std::vector<double> counts_;
};

// What the pilot needs of the integrator: the cache's settings but for its ratio and what its
// pool holds, which each candidate gives (one cache is built per distinct kind and pilot pass).
struct PilotSetup {
  const bidir::BidirOptions& options;
  const cache::CacheSettings& settings;
  int connections = 10;  // K
  const std::vector<Candidate>& candidates;  // bdpt first: ties go to it
  int passes = 4, step = 4;
};

struct PilotOutcome {
  size_t chosen = 0;      // index into the candidates
  std::string candidates; // each candidate's relative variance of one pass and its cost
  std::string work;       // what one pass traces and computes, per phase
  size_t pixels = 0;
  int passes = 0;  // pilot passes made: fewer than asked when one candidate won clearly after two
  uint64_t clamped = 0;
};

// The pilot passes (their own sample streams: pass numbers no render reaches) and the choice.
PilotOutcome runPilot(const Scene& scene, const Sampler& prototype, const PilotSetup& setup);

}  // namespace pcbpt
}  // namespace lp
