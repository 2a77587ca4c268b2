#include "core/float_mode.h"
#include <pmmintrin.h>
#include <tbb/task_scheduler_observer.h>
#include <xmmintrin.h>

namespace lp {

void setRenderFloatMode() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

namespace {

// Sets the mode on every tbb thread that enters the arena. Made once and never destroyed:
// tbb frees an observer's bookkeeping lazily, after the observer is gone, which a process
// that ends first (a test, the fuzzer) reports as a leak.
struct Observer : tbb::task_scheduler_observer {
  Observer() { observe(true); }
  void on_scheduler_entry(bool) override { setRenderFloatMode(); }
};

void observeOnce() {
  static Observer* const observer = new Observer();
  (void)observer;
}

}  // namespace

RenderFloatMode::RenderFloatMode() : previous_(_mm_getcsr()) {
  setRenderFloatMode();
  observeOnce();
}

RenderFloatMode::~RenderFloatMode() { _mm_setcsr(previous_); }

}  // namespace lp
