// The floating-point mode of the threads that build and render a scene: results too small for a
// normal float become zero, and such inputs are read as zero (SSE's flush-to-zero and
// denormals-are-zero). Embree asks for this mode for speed, and until 2026-12-18 its BVH build
// left it set, by accident, on the threads that then rendered; the parallel scene build changed
// which threads it touched, so the mode is now set on purpose, for the build (buildScene) and
// the render (render()). Values below 1e-38 are lost either way, and every thread works in the
// same mode, so a scene and its image are the same for any thread count, also for the second
// scene of a command line.
#pragma once

namespace lp {

// Sets the mode on this thread while it lives (restoring the thread's own at the end) and, from
// the first one on, on every tbb thread that enters the arena, for the rest of the process.
class RenderFloatMode {
 public:
  RenderFloatMode();
  ~RenderFloatMode();
  RenderFloatMode(const RenderFloatMode&) = delete;
  RenderFloatMode& operator=(const RenderFloatMode&) = delete;

 private:
  unsigned previous_ = 0;
};

// Sets the mode on the calling thread (for work that may have started before a RenderFloatMode).
void setRenderFloatMode();

}  // namespace lp
