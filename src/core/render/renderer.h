// The render loop: whole passes of one sample per pixel over tiles, on oneTBB threads. Pixel
// samples are keyed by (pixel, pass, seed) and tiles are merged in a fixed order, so the image
// is the same for any thread count. Stops after the sample count, the time limit, or an
// interrupt (Ctrl-C), always at a pass boundary.
//
// The number of passes has one owner, the sensor's sampler: render() takes its sampleCount
// (the command line's --spp sets it) and leaves in it the number of passes the image holds, so
// that whatever describes the image (the EXR header) names one sample count.
#pragma once
#include "core/image/image.h"
#include "core/interrupt.h"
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
};

struct RenderResult {
  Image image;
  uint32_t passes = 0;
  double seconds = 0.0;
  Counters counters;
  bool interrupted = false;
};

// Renders the sampler's sampleCount passes (or what the time limit allows), then sets the
// sampleCount to the passes rendered. Throws LoadError for a scene without an integrator.
RenderResult render(Scene& scene, const RenderOptions& options);

// The interrupt flag and its signal handlers: core/interrupt.h.

}  // namespace lp
