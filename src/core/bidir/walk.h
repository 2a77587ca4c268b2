// Random walks from the sensor and from an emitter, with Russian roulette (Mitsuba 0.6's
// rule: from depth rrDepth on, continue with probability min(max throughput * eta^2, 0.95)),
// writing vertices into caller-owned storage (no allocation).
#pragma once
#include "core/bidir/vertex.h"
#include "core/sampler/sampler.h"

namespace lp {

class Scene;

namespace bidir {

struct WalkLimits {
  int maxVertices = 2;  // including the sensor or emitter vertex; at most the storage capacity
  int rrDepth = 5;      // Russian roulette decides about vertices deeper than this (in segments)
};

// z_0 at the sensor, then the hits of `ray` (a ray sampleRay() made, with its weight). Returns
// the number of vertices written to `out`. A ray leaving the scene ends the walk with an
// Environment vertex when the scene has emitters at infinity.
int traceSensorPath(const Scene& scene, const Ray& ray, const Spectrum& weight, Sampler& sampler,
                    const WalkLimits& limits, PathVertex* out);

// y_0 on an emitter chosen by power, then the hits of an emitted ray. Returns the number of
// vertices written (0 when the scene has no emitter or the emitted ray failed).
int traceEmitterPath(const Scene& scene, Sampler& sampler, const WalkLimits& limits, PathVertex* out);

}  // namespace bidir
}  // namespace lp
