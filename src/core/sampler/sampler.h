// Samplers produce the random numbers of one pixel sample. Each sample's stream is keyed by
// (pixel, sample index, seed), never by thread, so an image does not depend on the thread
// count and any single pixel sample can be replayed.
#pragma once
#include "core/math/vec.h"
#include "core/object.h"
#include <memory>

namespace lp {

class Sampler : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::Sampler; }
  int sampleCount() const { return sampleCount_; }
  void setSampleCount(int n) { sampleCount_ = n; }
  uint64_t seed() const { return seed_; }
  void setSeed(uint64_t s) { seed_ = s; }

  virtual std::unique_ptr<Sampler> clone() const = 0;
  // Starts the stream of sample `index` of `pixel`. Dimension counting restarts at 0.
  virtual void startPixelSample(const Vec2i& pixel, uint32_t index) = 0;
  // Starts a stream not tied to a pixel (light paths and caches of one pass): keyed by
  // (stream, index, seed), all 64 bits of the index.
  virtual void startStream(uint64_t stream, uint64_t index) = 0;
  virtual float next1D() = 0;
  virtual Point2 next2D() = 0;

 protected:
  int sampleCount_ = 4;
  uint64_t seed_ = 0;
};

}  // namespace lp
