// Runs pixel samples the way the bdpt plugin does (its two walks, then bidir::runStrategies
// with the plugin's StrategyRecorder) and hands every sample the recorder takes to a test,
// together with the full path it stands for: x_0 (on an emitter) .. x_{n-1} (the sensor).
// The tests of this folder check those paths, so they exercise the integrators' own strategy
// loop and connections rather than a copy of them.
#pragma once
#include "core/bidir/strategies.h"
#include "core/bidir/walk.h"
#include "core/emitter/emitter.h"
#include "core/scene/scene.h"
#include <functional>
#include <gtest/gtest.h>
#include <vector>

namespace lptest {

struct RecordedSample {
  int s = 0, t = 0;
  lp::Spectrum value;                      // unweighted f / p
  const lp::bidir::MisPath* mis = nullptr; // the MIS view the connection filled
  double weight = 0.0;                     // the recorder's MIS weight
  std::vector<lp::bidir::PathVertex> x;    // y_0 .. y_{s-1} z_{t-1} .. z_0
  const lp::Emitter* emitter = nullptr;    // the emitter x_0 stands for
};

class StrategyRun final : public lp::bidir::StrategyObserver {
 public:
  using Visit = std::function<void(const RecordedSample&)>;

  StrategyRun(const lp::Scene& scene, const lp::bidir::BidirOptions& options)
      : scene_(scene), options_(options), z_(size_t(options.sensorVertices())),
        y_(size_t(options.emitterVertices())), mis_(z_.size() + y_.size() + 1), counts_(mis_.size() + 1) {}

  // One pixel sample of `pixel` (the sampler already started for it), as bdpt renders it.
  void pixelSample(const lp::Vec2i& pixel, lp::Sampler& sampler, const Visit& visit) {
    using namespace lp::bidir;
    visit_ = &visit;
    const lp::Point2 raster = lp::Point2(pixel) + sampler.next2D();
    lp::Ray ray;
    const lp::Spectrum w = scene_.sensor().sampleRay(raster, sampler.next2D(), ray);
    paths_ = Subpaths{};
    paths_.z = z_.data();
    paths_.nz = traceSensorPath(scene_, ray, w, sampler, {options_.sensorVertices(), options_.rrDepth}, z_.data());
    paths_.y = y_.data();
    paths_.ny = traceEmitterPath(scene_, sampler, {options_.emitterVertices(), options_.rrDepth}, y_.data());
    resetMade();
    MisPath mis{mis_.data(), 0, &made_};
    // No film: what reaches the sink is not looked at.
    lp::ImageBlock block;
    lp::SplatList splats;
    lp::Counters counters;
    lp::SampleSink sink(block, splats, counters, 1.f);
    StrategyRecorder recorder(options_, StrategyCounts{options_.lightImage}, images_, sink, counts_.data());
    recorder.setObserver(this);
    runStrategies(scene_, paths_, raster, sampler, options_, StrategySet::All, mis, recorder);
    visit_ = nullptr;
  }

  void observe(int s, int t, const lp::Spectrum& value, const lp::bidir::MisPath& mis, double weight) override {
    using namespace lp::bidir;
    RecordedSample r;
    r.s = s;
    r.t = t;
    r.value = value;
    r.mis = &mis;
    r.weight = weight;
    // The vertex a connection made itself (connect.h, MisPath::madeVertex): y_0 of next-event
    // estimation (s = 1), z_0 of a sensor connection (t = 1). It is written only by those
    // connections, and cleared after every sample.
    const bool madeLight = s == 1 && made_.kind == VertexKind::Emitter;
    const bool madeSensor = t == 1;
    if (madeSensor) {
      EXPECT_EQ(int(made_.kind), int(VertexKind::Sensor)) << "t = 1 without its sensor vertex";
    }
    for (int k = 0; k < s; ++k) r.x.push_back(k == 0 && madeLight ? made_ : y_[size_t(k)]);
    for (int k = t - 1; k >= 0; --k) r.x.push_back(k == 0 && madeSensor ? made_ : z_[size_t(k)]);
    r.emitter = s > 0 ? r.x[0].emitter : emitterSeenBy(r.x[0]);
    resetMade();
    if (r.emitter) (*visit_)(r);
    else ADD_FAILURE() << "(s=" << s << ", t=" << t << "): cannot tell which emitter x_0 stands for";
  }

 private:
  void resetMade() {
    made_ = lp::bidir::PathVertex{};
    made_.kind = lp::bidir::VertexKind::Surface;  // neither Emitter nor Sensor: nothing made
  }
  // s = 0: the emitter the sensor walk found. runStrategies tries every emitter at infinity for
  // an Environment vertex; the one the sample came from is the one that is not black there.
  const lp::Emitter* emitterSeenBy(const lp::bidir::PathVertex& v) const {
    if (v.kind != lp::bidir::VertexKind::Environment) return v.emitter;
    const lp::Emitter* found = nullptr;
    for (const lp::Emitter* e : scene_.infiniteEmitters())
      if (!lp::isBlack(e->evalEnvironment(v.toSky))) {
        if (found) return nullptr;  // ambiguous: the scenes of these tests avoid it
        found = e;
      }
    return found;
  }

  const lp::Scene& scene_;
  const lp::bidir::BidirOptions options_;
  std::vector<lp::bidir::PathVertex> z_, y_;
  std::vector<lp::bidir::MisVertex> mis_;
  std::vector<double> counts_;
  lp::bidir::StrategyImages images_;  // not configured: no per-strategy images
  lp::bidir::Subpaths paths_;
  lp::bidir::PathVertex made_;
  const Visit* visit_ = nullptr;
};

}  // namespace lptest
