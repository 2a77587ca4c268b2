// `bdpt`: bidirectional path tracing (Veach and Guibas 1995; Veach's thesis, ch. 10): per pixel
// sample one sensor subpath and one emitter subpath, then every strategy (s, t) weighted by MIS
// over all strategies of its path. Everything but the plugin's shape lives in core/bidir.
#include "core/bidir/path_storage.h"
#include "core/bidir/strategies.h"
#include "core/integrator/integrator.h"
#include "core/plugin/plugin.h"
#include "core/scene/scene.h"

namespace lp {
namespace {

class BidirectionalPathTracer final : public Integrator {
 public:
  explicit BidirectionalPathTracer(const Properties& props) : options_(bidir::readBidirOptions(props)) {}

  void preprocess(const Scene& scene, const Sampler&) override {
    // The parts split every path length alike, so the two add up to the image (strategy
    // images stop at strategyImageLength): what pcbpt's two parts are, for comparing the two.
    images_.configure(scene.sensor().film(), options_.strategyImageLength(), {"inner", "boundary"});
  }

  void renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler, SampleSink& sink) const override {
    using namespace bidir;
    PathStorage& store = threadPathStorage();
    Point2 raster;
    const Subpaths paths = traceSubpaths(scene, pixel, sampler, options_, store, raster);
    MisPath mis{store.mis, 0};
    StrategyRecorder recorder(options_, StrategyCounts{options_.lightImage}, images_, sink, store.counts);
    recorder.setPart(StrategyRecorder::InnerOrBoundary);
    runStrategies(scene, paths, raster, sampler, options_, StrategySet::All, mis, recorder);
    sink.add(raster, recorder.pixelValue());
  }

  std::vector<std::pair<std::string, std::string>> parameters() const override { return options_.parameters(); }
  std::vector<std::pair<std::string, Image>> extraImages(uint32_t passes) const override {
    return images_.images(passes);
  }
  std::string toString() const override { return "bdpt[" + options_.describe() + "]"; }

 private:
  bidir::BidirOptions options_;
  bidir::StrategyImages images_;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(integrator, "bdpt", lp::BidirectionalPathTracer,
                 "Bidirectional path tracer: every strategy (s, t), combined by multiple importance sampling.\n"
                 LP_BIDIR_OPTIONS_DOC)
