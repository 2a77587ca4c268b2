#include "core/render/renderer.h"
#include "core/error.h"
#include "core/float_mode.h"
#include "core/render/pass_film.h"
#include "core/render/progress.h"
#include "core/scene/scene.h"
#include <algorithm>
#include <chrono>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace lp {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A rank's parcel header after a round (render_group.h).
enum ParcelField { Status = 0, HasSplats = 1, InterruptSeen = 2 };
enum PassStatus : int64_t { NoPass = 0, WholePass = 1, InterruptedPass = 2 };
// Rank 0's decision after a round, broadcast to every rank.
enum Decision { GoOn = 0, PassesSoFar = 1, WasInterrupted = 2, DecisionFields = 3 };

Image develop(Film& film, const std::vector<ImageBlock>& sums, uint32_t passes) {
  // Fixed merge order: the result does not depend on which thread rendered which tile.
  film.clearPixels();
  for (const ImageBlock& b : sums) film.merge(b);
  return film.develop(passes ? 1.0 / double(passes) : 0.0);
}

Counters difference(const Counters& after, const Counters& before) {
  Counters d;
  d.rays = after.rays - before.rays;
  d.shadowRays = after.shadowRays - before.shadowRays;
  d.samples = after.samples - before.samples;
  d.invalidSamples = after.invalidSamples - before.invalidSamples;
  d.splats = after.splats - before.splats;
  return d;
}

// Renders one pass into the tiles' blocks and splat lists; false when an interrupt left tiles
// out (the pass is then dropped: a pixel of a half pass would hold one sample fewer).
bool renderPass(Scene& scene, Integrator& integrator, Film& film, Sampler& prototype,
                tbb::enumerable_thread_specific<std::unique_ptr<Sampler>>& samplers, std::vector<Tile>& tiles,
                uint32_t pass) {
  integrator.beginPass(scene, pass, prototype);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
    setRenderFloatMode();  // a thread that joined before render() began (float_mode.h); one ldmxcsr a range
    Sampler& sampler = *samplers.local();
    for (size_t ti = range.begin(); ti != range.end(); ++ti) {
      Tile& tile = tiles[ti];
      tile.renderedThisPass = false;
      // An interrupt is answered within a tile's time, not a pass's (16 s for bdpt at 1024 x
      // 1024): the remaining tiles are skipped.
      if (interruptRequested()) continue;
      tile.block.clear();
      tile.splats.clear();
      SampleSink sink(tile.block, tile.splats, threadCounters(), film.lightImageScale());
      for (int y = tile.offset.y; y < tile.offset.y + tile.size.y; ++y)
        for (int x = tile.offset.x; x < tile.offset.x + tile.size.x; ++x) {
          sampler.startPixelSample(Vec2i(x, y), pass);
          integrator.renderSample(scene, Vec2i(x, y), sampler, sink);
        }
      tile.renderedThisPass = true;
    }
  });
  integrator.endPass(scene, pass);
  for (const Tile& t : tiles)
    if (!t.renderedThisPass) return false;
  return true;
}

}  // namespace

RenderResult render(Scene& scene, const RenderOptions& options) {
  RenderGroup& group = options.group ? *options.group : soloGroup();
  const int ranks = group.size(), me = group.rank();
  const bool root = me == 0;
  Sensor& sensor = scene.sensor();
  Film& film = sensor.film();
  if (!scene.integratorPtr()) throw LoadError("the scene has no integrator to render with");
  Integrator& integrator = scene.integrator();
  Sampler& prototype = sensor.sampler();
  const uint64_t spp = uint64_t(prototype.sampleCount());
  const bool unlimited = options.timeLimit > 0.0 && !options.stopAtSampleCount;

  const RenderFloatMode floatMode;
  film.clear();
  std::vector<Tile> tiles = makeTiles(film);
  PassFilm passFilm(film, tiles);
  // Rank 0's sum of the passes, per tile (the other ranks only send their passes).
  std::vector<ImageBlock> sums;
  if (root)
    for (const Tile& t : tiles) sums.push_back(t.block);
  Parcel parcel;
  parcel.body.assign(passFilm.doubleCount(), 0.0);
  tbb::enumerable_thread_specific<std::unique_ptr<Sampler>> samplers([&] { return prototype.clone(); });
  const Counters before = totalCounters();
  const auto start = Clock::now();
  auto elapsed = [&] { return secondsSince(start); };

  Progress progress(options.progress && root, unlimited ? 0.0 : double(spp), options.timeLimit);
  integrator.preprocess(scene, prototype);
  RenderResult result;
  RankShare mine;
  // -p caps the threads through a global_control; the arena alone would report every core.
  mine.threads = int(std::min<size_t>(size_t(tbb::this_task_arena::max_concurrency()),
                                      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  double lastWrite = 0.0;
  size_t nextCheckpoint = 0;
  uint32_t passes = 0;  // in the image: the first `passes` passes, rank 0's count shared each round
  for (uint64_t round = 0;; ++round) {
    const uint64_t pass = round * uint64_t(ranks) + uint64_t(me);
    parcel.header = {NoPass, 0, 0, int64_t(pass)};
    parcel.withBody = false;
    if (unlimited || pass < spp) {
      parcel.header[Status] = InterruptedPass;
      if (!interruptRequested() && renderPass(scene, integrator, film, prototype, samplers, tiles, uint32_t(pass))) {
        parcel.header[Status] = WholePass;
        parcel.header[HasSplats] = passFilm.store(film, tiles, parcel.body);
        parcel.withBody = true;
        ++mine.passes;
      }
    }
    parcel.header[InterruptSeen] = interruptRequested();

    // Rank r's pass is the round's r-th, so rank order is pass order. The image keeps the first
    // passes only: after a pass that is missing (interrupted, or past the sample count) the
    // round's later passes are dropped, so the image is always that of a --spp render.
    const auto exchangeStart = Clock::now();
    bool prefixEnded = false, interrupted = false;
    group.gatherAtRoot(parcel, [&](int, const Parcel& p) {
      interrupted = interrupted || p.header[InterruptSeen] || p.header[Status] == InterruptedPass;
      if (prefixEnded || p.header[Status] != WholePass) {
        prefixEnded = true;
        return;
      }
      const auto addStart = Clock::now();
      passFilm.addTo(p.body, p.header[HasSplats] != 0, sums, film);
      result.reductionSeconds += secondsSince(addStart);
      ++passes;
    });
    std::vector<int64_t> decision(DecisionFields, 0);
    if (root) {
      interrupted = interrupted || interruptRequested();
      bool goOn = !interrupted;
      if (!unlimited && (round + 1) * uint64_t(ranks) >= spp) goOn = false;
      if (options.timeLimit > 0.0 && elapsed() >= options.timeLimit) goOn = false;
      decision = {goOn, passes, interrupted};
    }
    group.broadcastFromRoot(decision);
    mine.exchangeSeconds += secondsSince(exchangeStart);
    passes = uint32_t(decision[PassesSoFar]);
    result.interrupted = decision[WasInterrupted] != 0;

    if (root && passes > 0 && !result.interrupted) {
      progress.update(double(passes), elapsed());
      if (nextCheckpoint < options.checkpoints.size() && options.onCheckpoint &&
          elapsed() >= options.checkpoints[nextCheckpoint]) {
        const double now = elapsed();
        prototype.setSampleCount(int(passes));
        const Image image = develop(film, sums, passes);
        for (; nextCheckpoint < options.checkpoints.size() && now >= options.checkpoints[nextCheckpoint]; ++nextCheckpoint)
          options.onCheckpoint(image, passes, now, nextCheckpoint);
      }
      if (options.writeInterval > 0.0 && options.onIntermediate && elapsed() - lastWrite >= options.writeInterval) {
        lastWrite = elapsed();
        prototype.setSampleCount(int(passes));
        options.onIntermediate(develop(film, sums, passes), passes, lastWrite);
      }
    }
    if (!decision[GoOn]) break;
  }
  progress.finish(elapsed());
  if (passes > 0) prototype.setSampleCount(int(passes));  // the image's count (nothing is written for 0)
  result.passes = passes;
  result.seconds = elapsed();
  result.passFilmBytes = passFilm.doubleCount() * sizeof(double);

  // The counters and the ranks' shares, summed over the ranks (each fills its own slots).
  const Counters c = difference(totalCounters(), before);
  std::vector<int64_t> totals = {int64_t(c.rays), int64_t(c.shadowRays), int64_t(c.samples),
                                 int64_t(c.invalidSamples), int64_t(c.splats)};
  const size_t shares = totals.size();
  totals.resize(shares + 3 * size_t(ranks), 0);
  totals[shares + 3 * size_t(me)] = mine.passes;
  totals[shares + 3 * size_t(me) + 1] = mine.threads;
  totals[shares + 3 * size_t(me) + 2] = int64_t(mine.exchangeSeconds * 1e6);
  group.sumOverRanks(totals);
  result.counters.rays = uint64_t(totals[0]);
  result.counters.shadowRays = uint64_t(totals[1]);
  result.counters.samples = uint64_t(totals[2]);
  result.counters.invalidSamples = uint64_t(totals[3]);
  result.counters.splats = uint64_t(totals[4]);
  for (int r = 0; r < ranks; ++r) {
    const int64_t* s = &totals[shares + 3 * size_t(r)];
    result.ranks.push_back(RankShare{uint32_t(s[0]), int(s[1]), double(s[2]) * 1e-6});
  }
  if (root) result.image = develop(film, sums, passes);
  return result;
}

}  // namespace lp
