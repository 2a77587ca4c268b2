#include "core/float_mode.h"
#include <pmmintrin.h>
#include <tbb/task_scheduler_observer.h>
#include <xmmintrin.h>

namespace lp {

void setRenderFloatMode() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

struct RenderFloatMode::Observer : tbb::task_scheduler_observer {
  Observer() { observe(true); }
  ~Observer() override { observe(false); }
  void on_scheduler_entry(bool) override { setRenderFloatMode(); }
};

RenderFloatMode::RenderFloatMode() : previous_(_mm_getcsr()) {
  setRenderFloatMode();
  observer_ = std::make_unique<Observer>();
}

RenderFloatMode::~RenderFloatMode() {
  observer_.reset();
  _mm_setcsr(previous_);
}

}  // namespace lp
