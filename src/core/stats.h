// Per-thread counters, summed once a render is done (no atomics on the hot path).
#pragma once
#include <cstdint>

namespace lp {

struct Counters {
  uint64_t rays = 0;          // closest-hit queries
  uint64_t shadowRays = 0;    // any-hit (visibility) queries
  uint64_t samples = 0;       // values handed to the film
  uint64_t invalidSamples = 0;  // NaN, Inf or negative values dropped before the film
  uint64_t splats = 0;        // light-image splats

  Counters& operator+=(const Counters& o) {
    rays += o.rays;
    shadowRays += o.shadowRays;
    samples += o.samples;
    invalidSamples += o.invalidSamples;
    splats += o.splats;
    return *this;
  }
};

// This thread's counters (registered on first use).
Counters& threadCounters();
// The sum over all threads; call when no render is running.
Counters totalCounters();
void resetCounters();

}  // namespace lp
