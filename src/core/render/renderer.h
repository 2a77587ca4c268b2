// The render loop: whole passes of one sample per pixel over tiles, on oneTBB threads. Pixel
// samples are keyed by (pixel, pass, seed) and tiles are merged in a fixed order, so the image
// is the same for any thread count. Stops after the sample count, the time limit, or an
// interrupt (Ctrl-C), always at a pass boundary.
#pragma once
#include "core/image/image.h"
#include "core/stats.h"
#include <cstdint>
#include <functional>

namespace lp {

class Scene;

struct RenderOptions {
  uint32_t spp = 0;          // 0: the sampler's sampleCount
  bool sppGiven = false;     // with a time limit: stop at spp too
  double timeLimit = 0.0;    // seconds; 0 = none
  bool progress = true;
  double writeInterval = 0.0;  // seconds between onIntermediate calls; 0 = never
  std::function<void(const Image&, uint32_t passes, double seconds)> onIntermediate;
};

struct RenderResult {
  Image image;
  uint32_t passes = 0;
  double seconds = 0.0;
  Counters counters;
  bool interrupted = false;
};

RenderResult render(Scene& scene, const RenderOptions& options);

// Installs SIGINT/SIGTERM handlers that ask the running render to stop after its pass.
void installInterruptHandler();
void requestInterrupt();
bool interruptRequested();
void clearInterrupt();

}  // namespace lp
