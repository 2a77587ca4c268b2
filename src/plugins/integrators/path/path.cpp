// `path`: unidirectional path tracing with next-event estimation, both strategies combined by
// the power heuristic (Veach and Guibas, "Optimally Combining Sampling Techniques for Monte
// Carlo Rendering", SIGGRAPH 1995), Russian roulette after rrDepth (Mitsuba 0.6's rule:
// continue with probability min(max throughput * eta^2, 0.95)).
#include "core/accel/ray_offset.h"
#include "core/bsdf/bsdf.h"
#include "core/integrator/integrator.h"
#include "core/plugin/plugin.h"
#include "core/scene/scene.h"
#include <sstream>

namespace lp {
namespace {

float powerHeuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.f ? a2 / (a2 + b2) : 0.f;
}

class PathTracer final : public Integrator {
 public:
  explicit PathTracer(const Properties& props) {
    maxDepth_ = props.getInt32("maxDepth", -1);
    rrDepth_ = props.getInt32("rrDepth", 5);
    strictNormals_ = props.getBool("strictNormals", false);
    hideEmitters_ = props.getBool("hideEmitters", false);
    if (maxDepth_ < -1 || maxDepth_ == 0) props.fail("maxDepth", "must be -1 (unbounded) or at least 1");
    if (rrDepth_ <= 0) props.fail("rrDepth", "must be at least 1");
  }

  void renderSample(const Scene& scene, const Vec2i& pixel, Sampler& sampler, SampleSink& sink) const override {
    const Point2 raster = Point2(pixel) + sampler.next2D();
    Ray ray;
    const Spectrum weight = scene.sensor().sampleRay(raster, sampler.next2D(), ray);
    sink.add(raster, weight * Li(scene, ray, sampler));
  }

  Spectrum Li(const Scene& scene, Ray ray, Sampler& sampler) const {
    Spectrum L(0.f), beta(1.f);
    float eta = 1.f;
    float prevPdf = 0.f;
    bool prevDelta = true;
    Point3 prevP = ray.o;
    SurfaceInteraction si;
    bool hit = scene.intersect(ray, si);
    // Mitsuba's hideEmitters hides emitters until the path has scattered at a non-null lobe,
    // so lights seen through a mask or an index-matched boundary stay hidden too.
    bool scattered = false;
    for (int depth = 1;; ++depth) {
      const bool showEmitters = !hideEmitters_ || scattered;
      if (!hit) {
        if (!scene.infiniteEmitters().empty() && showEmitters)
          L += beta * environment(scene, ray.d, prevP, prevPdf, prevDelta);
        break;
      }
      if (const Emitter* e = si.shape->emitter(); e && showEmitters) {
        const Spectrum Le = e->eval(si, -ray.d);
        if (!isBlack(Le)) {
          float w = 1.f;
          if (!prevDelta) {
            EmitterDirectSample ds{si.p, si.ng, ray.d, si.t, 0.f, false};
            w = powerHeuristic(prevPdf, scene.emitterPmf(*e) * e->pdfDirect(prevP, ds));
          }
          L += beta * Le * w;
        }
      }
      if (maxDepth_ > 0 && depth >= maxDepth_) break;
      // strictNormals: stop where the geometric and the shading normal put the incoming
      // direction on different sides (Mitsuba 0.6 path tracer).
      if (strictNormals_ && glm::dot(ray.d, si.ng) * Frame::cosTheta(si.wi) >= 0.f) break;
      const BSDF* bsdf = si.shape->bsdf();

      if (bsdf->hasSmoothLobe()) L += beta * directLight(scene, si, *bsdf, sampler);

      BSDFSample bs;
      const float uLobe = sampler.next1D();
      if (!bsdf->sample(si, si.wi, uLobe, sampler.next2D(), TransportMode::Radiance, bs)) break;
      const Vec3 wo = si.toWorld(bs.wo);
      if (strictNormals_ && glm::dot(si.ng, wo) * Frame::cosTheta(bs.wo) <= 0.f) break;
      beta *= bs.weight;
      eta *= bs.eta;
      scattered |= bs.sampledLobe != BSDFFlag::Null;
      prevPdf = bs.pdf;
      prevDelta = bs.isDelta();
      prevP = si.p;
      ray = spawnRay(si, wo);
      hit = scene.intersect(ray, si);

      if (depth + 1 > rrDepth_) {
        const float q = std::min(maxComponent(beta) * eta * eta, 0.95f);
        if (sampler.next1D() >= q) break;
        beta /= q;
      }
    }
    return L;
  }

  std::vector<std::pair<std::string, std::string>> parameters() const override {
    return {{"maxDepth", std::to_string(maxDepth_)}, {"rrDepth", std::to_string(rrDepth_)},
            {"strictNormals", strictNormals_ ? "true" : "false"}, {"hideEmitters", hideEmitters_ ? "true" : "false"}};
  }
  std::string toString() const override {
    std::ostringstream os;
    os << "path[maxDepth=" << maxDepth_ << ", rrDepth=" << rrDepth_ << (hideEmitters_ ? ", hideEmitters" : "") << "]";
    return os.str();
  }

 private:
  Spectrum environment(const Scene& scene, const Vec3& d, const Point3& prevP, float prevPdf, bool prevDelta) const {
    Spectrum L(0.f);
    for (const Emitter* e : scene.infiniteEmitters()) {
      const Spectrum Le = e->evalEnvironment(d);
      if (isBlack(Le)) continue;
      float w = 1.f;
      if (!prevDelta) {
        EmitterDirectSample ds{prevP + d, Normal3(0.f), d, Infinity, 0.f, false};
        w = powerHeuristic(prevPdf, scene.emitterPmf(*e) * e->pdfDirect(prevP, ds));
      }
      L += Le * w;
    }
    return L;
  }

  // Next-event estimation: one emitter sample, weighted against BSDF sampling.
  Spectrum directLight(const Scene& scene, const SurfaceInteraction& si, const BSDF& bsdf, Sampler& sampler) const {
    float pmf;
    const float uLight = sampler.next1D();
    const Point2 uPos = sampler.next2D();
    const Emitter* e = scene.sampleEmitter(uLight, pmf);
    if (!e || !(pmf > 0.f)) return Spectrum(0.f);
    EmitterDirectSample ds;
    const Spectrum Li = e->sampleDirect(si.p, uPos, ds);
    if (isBlack(Li)) return Spectrum(0.f);
    const Vec3 wo = si.toLocal(ds.d);
    if (strictNormals_ && glm::dot(si.ng, ds.d) * Frame::cosTheta(wo) <= 0.f) return Spectrum(0.f);
    const Spectrum f = bsdf.eval(si, si.wi, wo, TransportMode::Radiance);
    if (isBlack(f)) return Spectrum(0.f);
    const Ray shadow = std::isinf(ds.dist) ? spawnRay(si, ds.d) : spawnRayTo(si, ds.p, ds.n);
    if (scene.occluded(shadow)) return Spectrum(0.f);
    const float w = ds.delta ? 1.f : powerHeuristic(ds.pdf * pmf, bsdf.pdf(si, si.wi, wo, TransportMode::Radiance));
    return f * std::abs(Frame::cosTheta(wo)) * Li * (w / pmf);
  }

  int maxDepth_ = -1, rrDepth_ = 5;
  bool strictNormals_ = false, hideEmitters_ = false;
};

}  // namespace
}  // namespace lp

LP_EXPORT_PLUGIN(integrator, "path", lp::PathTracer,
                 "Unidirectional path tracer with next-event estimation and MIS (power heuristic).\n"
                 "- maxDepth (integer, -1): longest path in segments; 1 = emitters seen directly, 2 = direct light, -1 = unbounded\n"
                 "- rrDepth (integer, 5): path depth from which Russian roulette starts\n"
                 "- strictNormals (boolean, false): drop paths whose directions disagree between shading and geometric normals\n"
                 "- hideEmitters (boolean, false): emitters seen directly (or only through null lobes such as masks) appear black")
