// The strategies (s, t) of one pixel sample of a bidirectional integrator, shared by bdpt and
// pcbpt: the loop over one sensor subpath and one emitter subpath (Veach's thesis, ch. 10),
// and what happens to each strategy's sample: its MIS weight over all strategies of its path,
// the inner-path filter, the film, and the per-strategy debug images.
#pragma once
#include "core/bidir/connect.h"
#include "core/bidir/options.h"
#include "core/bidir/path_storage.h"
#include "core/bidir/strategy_images.h"
#include "core/integrator/integrator.h"

namespace lp {
namespace bidir {

// Per-strategy sample counts c_s of the MIS weights (mis.h) that a configuration implies.
//
// s = 1 with t >= 2 may have two techniques: next-event estimation (count plainDirect) and,
// where pcbpt's cache joins emitter vertices (cacheDirect), the cache's draws of them (count
// cachedDirect). Their MIS densities are taken to be the same, next-event estimation's (the
// cache's true density M q(j) p(y_0) exists only for the pool's own vertices, so a path made
// another way could not be weighed with it; any weights that sum to one keep every technique
// unbiased, Veach's thesis sec. 9.2), so the two merge into one term of the sweep:
//   balance: c_1 = a + b, technique shares a / (a + b) and b / (a + b);
//   power:   c_1^2 = a^2 + b^2, shares a^2 / (a^2 + b^2) and b^2 / (a^2 + b^2).
// The cache's technique exists only for paths whose x_0 lies on an emitter it can join
// (cacheCanJoinEmitter): elsewhere a = 1, b = 0.
struct StrategyCounts {
  bool lightImage = true;  // without the light image, t = 1 takes no samples (c = 0)
  double innerCount = 1.0; // c_s of the strategies with s >= 2 and t >= 2
  double plainDirect = 1.0, cachedDirect = 0.0;  // a and b above
  // c_0 .. c_n for a path of n vertices whose x_0 lies on `first`, written into `scratch`
  // (n + 1 entries); nullptr when every count is one, which misWeight reads as the plain
  // balance (or power) heuristic.
  const double* fill(int n, double* scratch, const Emitter* first = nullptr,
                     MisHeuristic h = MisHeuristic::Balance) const;
  // a and b for a path of n vertices whose x_0 lies on `first`.
  void directCounts(int n, const Emitter* first, double& a, double& b) const;
  // The share of strategy s's weight that the sample's technique takes (`cached`: made by the
  // cache): below one only for s = 1, t >= 2 with two techniques.
  double share(int n, int s, bool cached, const Emitter* first, MisHeuristic h) const;
  // The weight of a sample of strategy s (misWeight times share).
  double weight(const MisPath& mis, int s, bool cached, MisHeuristic h, double* scratch) const;
};

// Sees every sample a StrategyRecorder takes, with the full MIS view of its path: the seam
// through which tests check the paths and weights of the integrators' own strategy loop.
class StrategyObserver {
 public:
  virtual ~StrategyObserver() = default;
  // The unweighted sample of strategy (s, t) (never black), its path and its MIS weight.
  virtual void observe(int s, int t, const Spectrum& value, const MisPath& mis, double weight) {}
  // The same with the sample's film position (`splat`: a light-image sample, anywhere on the
  // film), which pcbpt's pilot needs; by default it forwards to observe.
  // `cached`: a sample of pcbpt's cache (StrategyRecorder::record).
  virtual void observeAt(int s, int t, const Spectrum& value, const MisPath& mis, double weight,
                         const Point2& raster, bool splat, bool cached) {
    observe(s, t, value, mis, weight);
  }
};

// Takes the samples of one pixel sample's strategies.
class StrategyRecorder {
 public:
  StrategyRecorder(const BidirOptions& options, const StrategyCounts& counts, const StrategyImages& images,
                   SampleSink& sink, double* countScratch);
  // Tests and pcbpt's pilot passes; rendering leaves it unset. Not owned.
  void setObserver(StrategyObserver* observer) { observer_ = observer; }
  // The unweighted sample f / p of strategy (s, t) (black: no path; otherwise `mis` holds its
  // path), at film position `raster`; splat: a light-image sample (t = 1) anywhere on the film.
  // `cached`: made by pcbpt's cache (the technique of s = 1 it is, StrategyCounts).
  void record(int s, int t, const Spectrum& value, const MisPath& mis, const Point2& raster, bool splat,
              bool cached = false);
  // The weighted samples kept for the pixel itself (not splatted).
  const Spectrum& pixelValue() const { return pixel_; }
  // Later samples also go to this part image of StrategyImages (-1: none; InnerOrBoundary:
  // part 0 for s >= 2 and t >= 2, part 1 for the rest, the split pcbpt's parts make).
  void setPart(int part) { part_ = part; }
  static constexpr int InnerOrBoundary = -2;

 private:
  const BidirOptions& options_;
  const StrategyImages& images_;
  SampleSink& sink_;
  const StrategyCounts counts_;
  double* countScratch_;
  StrategyObserver* observer_ = nullptr;
  Spectrum pixel_{0.f};
  int part_ = -1;
};

// Which strategies runStrategies evaluates.
enum class StrategySet : uint8_t {
  All,       // every (s, t): bdpt
  Boundary,  // only s < 2 or t < 2 (emitter hits, next-event estimation, light tracing): pcbpt,
             // which makes the s >= 2, t >= 2 connections itself
  Inner,     // only s >= 2 and t >= 2: the rest of All, for pcbpt's pilot (no random numbers)
};

// One sensor subpath z_0 .. z_{nz-1} and one emitter subpath y_0 .. y_{ny-1} of the same sample.
struct Subpaths {
  const PathVertex* z = nullptr;
  int nz = 0;
  const PathVertex* y = nullptr;
  int ny = 0;
};

// The first draws of a bidirectional pixel sample, the same for bdpt and pcbpt: the film position
// in `pixel` (returned in `raster`), the camera ray, the sensor subpath and one emitter subpath,
// walked as far as `options` allows into `store`.
Subpaths traceSubpaths(const Scene& scene, const Vec2i& pixel, Sampler& sampler, const BidirOptions& options,
                       PathStorage& store, Point2& raster);

// Evaluates the strategies of `which` with s + t - 1 <= maxDepth and hands each sample to
// `out`; `raster` is the pixel sample's film position. The order of the sampler's draws is
// fixed (t = 2 .. nz with s = 0, 1, 2, ..., then t = 1), so images are reproducible.
// `joinableDirect` false: no s = 1 sample for emitters pcbpt's cache joins (its plainDirect = false:
// the cache's draws make those alone; their plain count is zero).
void runStrategies(const Scene& scene, const Subpaths& paths, const Point2& raster, Sampler& sampler,
                   const BidirOptions& options, StrategySet which, MisPath& mis, StrategyRecorder& out,
                   bool joinableDirect = true);

}  // namespace bidir
}  // namespace lp
