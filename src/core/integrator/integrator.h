// Integrators compute pixel samples. The core's render loop (render/renderer.h) owns the
// passes, tiles, threads and film; an integrator only answers "one sample of this pixel",
// plus optional per-pass work (PCBPT builds its cache there).
#pragma once
#include "core/film/film.h"
#include "core/math/vec.h"
#include "core/object.h"
#include "core/sampler/sampler.h"
#include "core/stats.h"
#include <string>
#include <utility>
#include <vector>

namespace lp {

class Scene;

// Where one tile's samples go. Invalid values (NaN, Inf, negative) are dropped and counted.
class SampleSink {
 public:
  // lightImageScale: Film::lightImageScale(), applied to every splat.
  SampleSink(ImageBlock& block, SplatList& splats, Counters& counters, float lightImageScale)
      : block_(block), splats_(splats), counters_(counters), lightImageScale_(lightImageScale) {}
  void add(const Point2& raster, const Spectrum& value) {
    if (!isValidRadiance(value)) {
      ++counters_.invalidSamples;
      return;
    }
    ++counters_.samples;
    block_.put(raster, value);
  }
  // A light-tracing contribution anywhere on the film (normalised by 1/spp at the end), as the
  // integrator estimates it for one light path per full-film pixel; the sink applies the crop.
  void splat(const Point2& raster, const Spectrum& unscaled) {
    const Spectrum value = unscaled * lightImageScale_;
    if (!isValidRadiance(value)) {
      ++counters_.invalidSamples;
      return;
    }
    if (isBlack(value)) return;
    ++counters_.splats;
    splats_.push_back(Splat{raster, value});
  }
  Counters& counters() { return counters_; }

 private:
  ImageBlock& block_;
  SplatList& splats_;
  Counters& counters_;
  float lightImageScale_;
};

class Integrator : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::Integrator; }
  // Once before the first pass.
  virtual void preprocess(const Scene& scene, const Sampler& samplerPrototype) {}
  // Before each pass (one sample per pixel); may use all threads itself.
  virtual void beginPass(const Scene& scene, uint32_t pass, const Sampler& samplerPrototype) {}
  // After each pass's pixels (the passes' own bookkeeping, e.g. timing).
  virtual void endPass(const Scene& scene, uint32_t pass) {}
  // One sample of `pixel`; the sampler was started for (pixel, pass).
  virtual void renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler, SampleSink& sink) const = 0;
  // Parameters for the EXR header: (name, value) pairs.
  virtual std::vector<std::pair<std::string, std::string>> parameters() const { return {}; }
  // The integrator's own figures of the render so far, as (name, value) pairs: printed in the
  // statistics block and written to the EXR header as lightpath.stats.<name>.
  virtual std::vector<std::pair<std::string, std::string>> statistics() const { return {}; }
  // Extra images (debug outputs such as per-strategy images) after `passes` passes.
  virtual std::vector<std::pair<std::string, Image>> extraImages(uint32_t passes) const { return {}; }
};

}  // namespace lp
