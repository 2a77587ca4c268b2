// `bdpt`: bidirectional path tracing (Veach and Guibas 1995; Veach's thesis, ch. 10) on the
// shared vertex, walk, connection and MIS code of core/bidir.
#pragma once
#include "core/bidir/mis.h"
#include "core/integrator/integrator.h"
#include "options.h"
#include "strategy_images.h"

namespace lp {

class BidirectionalPathTracer final : public Integrator {
 public:
  explicit BidirectionalPathTracer(const Properties& props);
  void preprocess(const Scene& scene, const Sampler& samplerPrototype) override;
  void renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler, SampleSink& sink) const override;
  std::vector<std::pair<std::string, std::string>> parameters() const override { return options_.parameters(); }
  std::vector<std::pair<std::string, Image>> extraImages(uint32_t passes) const override {
    return images_.images(passes);
  }
  std::string toString() const override;

 private:
  // The MIS weight of strategy s for the path in `mis`, with the sample counts this
  // configuration implies (t = 1 strategies count zero without the light image).
  double weight(const bidir::MisVertex* mis, int n, int s, double* counts) const;

  BdptOptions options_;
  float splatScale_ = 1.f;  // full film pixels / rendered pixels: light paths per pass cover the crop only
  StrategyImages images_;
};

}  // namespace lp
