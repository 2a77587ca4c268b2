#include "core/render/renderer.h"
#include "core/error.h"
#include "core/render/progress.h"
#include "core/scene/scene.h"
#include <chrono>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace lp {

namespace {

struct Tile {
  Vec2i offset, size;
  ImageBlock block;
  SplatList splats;
  ImageBlock beforePass;          // the block as this pass found it, to undo an interrupted pass
  bool renderedThisPass = false;
};

constexpr int TileSize = 32;

std::vector<Tile> makeTiles(const Film& film) {
  std::vector<Tile> tiles;
  const Vec2i off = film.cropOffset(), size = film.cropSize();
  for (int y = 0; y < size.y; y += TileSize)
    for (int x = 0; x < size.x; x += TileSize) {
      const Vec2i o(off.x + x, off.y + y);
      const Vec2i s(std::min(TileSize, size.x - x), std::min(TileSize, size.y - y));
      tiles.push_back(Tile{o, s, ImageBlock(o, s, &film.filter()), {}, ImageBlock(o, s, &film.filter()), false});
    }
  return tiles;
}

Image develop(Film& film, const std::vector<Tile>& tiles, uint32_t passes) {
  // Fixed merge order: the result does not depend on which thread rendered which tile.
  film.clearPixels();
  for (const Tile& t : tiles) film.merge(t.block);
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

}  // namespace

RenderResult render(Scene& scene, const RenderOptions& options) {
  using Clock = std::chrono::steady_clock;
  Sensor& sensor = scene.sensor();
  Film& film = sensor.film();
  if (!scene.integratorPtr()) throw LoadError("the scene has no integrator to render with");
  Integrator& integrator = scene.integrator();
  Sampler& prototype = sensor.sampler();
  const uint32_t spp = uint32_t(prototype.sampleCount());
  const bool unlimited = options.timeLimit > 0.0 && !options.stopAtSampleCount;

  film.clear();
  std::vector<Tile> tiles = makeTiles(film);
  tbb::enumerable_thread_specific<std::unique_ptr<Sampler>> samplers([&] { return prototype.clone(); });
  const Counters before = totalCounters();
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  Progress progress(options.progress, unlimited ? 0.0 : double(spp), options.timeLimit);
  integrator.preprocess(scene, prototype);
  RenderResult result;
  double lastWrite = 0.0;
  size_t nextCheckpoint = 0;
  uint32_t pass = 0;
  for (; unlimited || pass < spp; ++pass) {
    if (interruptRequested()) {
      result.interrupted = true;
      break;
    }
    if (options.timeLimit > 0.0 && pass > 0 && elapsed() >= options.timeLimit) break;
    integrator.beginPass(scene, pass, prototype);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
      Sampler& sampler = *samplers.local();
      for (size_t ti = range.begin(); ti != range.end(); ++ti) {
        // An interrupt is answered within a tile's time, not a pass's (16 s for bdpt at 1024 x
        // 1024): the remaining tiles are skipped and the pass is undone below.
        if (interruptRequested()) continue;
        Tile& tile = tiles[ti];
        tile.beforePass = tile.block;  // same size every pass: no allocation after the first
        tile.renderedThisPass = true;
        SampleSink sink(tile.block, tile.splats, threadCounters(), film.lightImageScale());
        for (int y = tile.offset.y; y < tile.offset.y + tile.size.y; ++y)
          for (int x = tile.offset.x; x < tile.offset.x + tile.size.x; ++x) {
            sampler.startPixelSample(Vec2i(x, y), pass);
            integrator.renderSample(scene, Vec2i(x, y), sampler, sink);
          }
      }
    });
    integrator.endPass(scene, pass);
    if (interruptRequested()) {
      // Interrupted inside the pass: the image keeps whole passes only (the light image is
      // normalised by the pass count, and a pixel of a half pass would hold one more sample).
      for (Tile& t : tiles) {
        if (t.renderedThisPass) t.block = t.beforePass;
        t.splats.clear();
        t.renderedThisPass = false;
      }
      result.interrupted = true;
      break;
    }
    for (Tile& t : tiles) {
      film.addSplats(t.splats);
      t.splats.clear();
      t.renderedThisPass = false;
    }
    progress.update(double(pass + 1), elapsed());
    if (nextCheckpoint < options.checkpoints.size() && options.onCheckpoint &&
        elapsed() >= options.checkpoints[nextCheckpoint]) {
      const double now = elapsed();
      prototype.setSampleCount(int(pass + 1));
      const Image image = develop(film, tiles, pass + 1);
      for (; nextCheckpoint < options.checkpoints.size() && now >= options.checkpoints[nextCheckpoint]; ++nextCheckpoint)
        options.onCheckpoint(image, pass + 1, now, nextCheckpoint);
    }
    if (options.writeInterval > 0.0 && options.onIntermediate && elapsed() - lastWrite >= options.writeInterval) {
      lastWrite = elapsed();
      prototype.setSampleCount(int(pass + 1));
      options.onIntermediate(develop(film, tiles, pass + 1), pass + 1, lastWrite);
    }
  }
  progress.finish(elapsed());
  if (pass > 0) prototype.setSampleCount(int(pass));  // the image's count (nothing is written for 0)
  result.passes = pass;
  result.seconds = elapsed();
  result.counters = difference(totalCounters(), before);
  result.image = develop(film, tiles, pass);
  return result;
}

}  // namespace lp
