// The render loop: whole passes of one sample per pixel over tiles, on oneTBB threads. Pixel
// samples are keyed by (pixel, pass, seed), tiles are merged in a fixed order, and the passes'
// films are added in pass order (pass_film.h), so the image is the same for any thread count
// and any number of processes. Stops after the sample count, the time limit, or an interrupt
// (Ctrl-C), always at a pass boundary.
//
// Several processes (a RenderGroup, render_group.h) render in rounds: in round k, rank r renders
// pass k * ranks + r; rank 0 adds the round's passes in pass order and decides whether another
// round follows. A process alone is the group of one and runs the same loop.
//
// The number of passes has one owner, the sensor's sampler: render() takes its sampleCount
// (the command line's --spp sets it) and leaves in it the number of passes the image holds, so
// that whatever describes the image (the EXR header) names one sample count.
#pragma once
#include "core/image/image.h"
#include "core/interrupt.h"
#include "core/render/render_group.h"
#include "core/stats.h"
#include <cstdint>
#include <functional>
#include <vector>

namespace lp {

class Scene;

struct RenderOptions {
  // With a time limit: whole passes until it is spent, however many that is, unless
  // stopAtSampleCount also stops at the sampler's sampleCount (--spp with --time-limit).
  double timeLimit = 0.0;    // seconds; 0 = none
  bool stopAtSampleCount = false;
  bool progress = true;
  double writeInterval = 0.0;  // seconds between onIntermediate calls; 0 = never
  // Gets each intermediate image; meanwhile the sampler's sampleCount is `passes`.
  std::function<void(const Image&, uint32_t passes, double seconds)> onIntermediate;
  // Increasing seconds: after the first pass to end at or past checkpoints[i], onCheckpoint
  // gets the image as it is then (an error-versus-time curve from one render); a pass that
  // crosses several checkpoints gives each of them the same image.
  std::vector<double> checkpoints;
  std::function<void(const Image&, uint32_t passes, double seconds, size_t checkpoint)> onCheckpoint;
  // The processes rendering this image together; null: this process alone. Only rank 0 shows
  // progress, calls onIntermediate and onCheckpoint, and gets the image.
  RenderGroup* group = nullptr;
};

// What one rank of a render did (render_group.h).
struct RankShare {
  uint32_t passes = 0;
  int threads = 0;
  double exchangeSeconds = 0.0;  // in the rounds' exchanges, waiting for slower ranks included
};

struct RenderResult {
  Image image;  // rank 0 only
  uint32_t passes = 0;
  double seconds = 0.0;
  Counters counters;  // summed over the ranks
  bool interrupted = false;
  std::vector<RankShare> ranks;  // one per rank, in rank order
  double reductionSeconds = 0.0;  // rank 0's time adding the passes' films into the image
  size_t passFilmBytes = 0;       // one pass's film as it travels to rank 0
};

// Renders the sampler's sampleCount passes (or what the time limit allows), then sets the
// sampleCount to the passes rendered; the same on every rank. Throws LoadError for a scene
// without an integrator (on every rank alike: the ranks load the same scene).
RenderResult render(Scene& scene, const RenderOptions& options);

// The interrupt flag and its signal handlers: core/interrupt.h.

}  // namespace lp
