// veach-bidir's glass egg mirrors the small lamp (radiance 12048) into pixels 148,146 and 149,146.
// Only the s = 0 strategy makes that path (camera -> delta reflection -> lamp), with probability
// 0.3% and 0.045% per sample, so two renders at test spp cannot estimate these pixels and the
// image-wide bias test blanks them (reference_test.cpp, unsampledHighlights). Their value is
// checked here instead: a deterministic quadrature of the path over each pixel against path's and
// bdpt's Monte Carlo means of many samples of that one pixel. maxDepth 2 leaves this the only path either
// integrator can make there (the pixel sees nothing but glass), so the two must agree with the
// quadrature within 4 standard errors (the standard error is about 2%, so the tolerance about
// 8%; it must stay under 10%, so a 20% error cannot pass). bdpt's camera subpath uses the
// sampler as path does, and its other strategies add nothing here, so the two estimates coincide.
// Limits: this checks the depth-2 mirror term only (the pixels' longer paths, e.g. light refracted
// through the egg, add about 0.5 and are not checked here), and the quadrature uses lightpath's
// own intersection, Fresnel and emitter code, so it checks the sampling, not the scene model.
// Mitsuba's all-depth reference values are printed.
#include "common/render.h"
#include "core/accel/ray_offset.h"
#include "core/bsdf/bsdf.h"
#include "core/bsdf/fresnel.h"
#include "core/emitter/emitter.h"
#include "core/film/film.h"
#include "core/integrator/integrator.h"
#include "core/sensor/sensor.h"
#include "core/stats.h"
#include <cmath>
#include <gtest/gtest.h>

namespace {

const float kGlassEta = 1.5f;  // veach-bidir/bench.xml, bsdf "Glass": intIOR 1.5, extIOR 1

std::string benchFile() { return lptest::sharedDir() + "/scenes/veach-bidir/bench.xml"; }

struct PixelQuadrature {
  lp::Spectrum value{0.f};
  double lampFraction = 0;  // share of the pixel whose mirror ray reaches the lamp
  bool onlyGlass = true;    // every sub-pixel ray hits a surface without a smooth lobe
};

// Midpoint rule over n x n sub-pixel positions (box filter: the pixel value is the plain average).
PixelQuadrature reflectedEmission(const lp::Scene& scene, const lp::Vec2i& pixel, int n) {
  PixelQuadrature q;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      lp::Ray ray;
      const lp::Point2 raster(pixel.x + (i + 0.5f) / n, pixel.y + (j + 0.5f) / n);
      scene.sensor().sampleRay(raster, {0.5f, 0.5f}, ray);
      lp::SurfaceInteraction si;
      if (!scene.intersect(ray, si) || !si.shape->bsdf() || si.shape->bsdf()->hasSmoothLobe()) {
        q.onlyGlass = false;
        continue;
      }
      // uLobe = 0 picks the reflection lobe; its weight is 1/prob, so take F itself.
      lp::BSDFSample bs;
      if (!si.shape->bsdf()->sample(si, si.wi, 0.f, {0.5f, 0.5f}, lp::TransportMode::Radiance, bs)) continue;
      if (bs.sampledLobe != lp::BSDFFlag::DeltaReflection) continue;
      const float F = lp::fresnelDielectric(lp::Frame::cosTheta(si.wi), kGlassEta);
      const lp::Vec3 d = si.toWorld(bs.wo);
      lp::SurfaceInteraction lamp;
      if (!scene.intersect(lp::spawnRay(si, d), lamp) || !lamp.shape->emitter()) continue;
      q.value += F * lamp.shape->emitter()->eval(lamp, -d);
      q.lampFraction += 1;
    }
  q.value /= float(n * n);
  q.lampFraction /= double(n) * n;
  return q;
}

struct PixelEstimate {
  glm::dvec3 mean{0.0}, standardError{0.0};
  long lampHits = 0;  // samples carrying the lamp (value > 1000)
};

// `count` samples of one pixel with the scene's integrator, one after the other.
PixelEstimate monteCarlo(const lp::Scene& scene, const lp::Vec2i& pixel, long count) {
  lp::Integrator& integrator = scene.integrator();
  std::unique_ptr<lp::Sampler> sampler = scene.sensor().sampler().clone();
  integrator.preprocess(scene, *sampler);
  lp::ImageBlock block(pixel, lp::Vec2i(1), &scene.sensor().film().filter());
  lp::SplatList splats;
  lp::Counters counters;
  lp::SampleSink sink(block, splats, counters, scene.sensor().film().lightImageScale());
  glm::dvec3 sum(0.0), sumSq(0.0);
  PixelEstimate e;
  for (long i = 0; i < count; ++i) {
    block.clear();
    sampler->startPixelSample(pixel, uint32_t(i));
    integrator.renderSample(scene, pixel, *sampler, sink);
    glm::dvec3 v(0.0);
    for (const glm::dvec4& d : block.data()) v += glm::dvec3(d);
    sum += v;
    sumSq += v * v;
    if (v.x > 1000) ++e.lampHits;
  }
  // One pixel through the integrator itself, not lp::render: the check of
  // lptest::renderExpectingValidSamples, on this sink's counters.
  EXPECT_EQ(counters.invalidSamples, 0u) << "pixel " << pixel.x << "," << pixel.y << ": NaN, Inf or negative samples";
  e.mean = sum / double(count);
  const glm::dvec3 variance = (sumSq / double(count) - e.mean * e.mean) * (double(count) / (count - 1));
  e.standardError = glm::sqrt(variance / double(count));
  return e;
}

struct HighlightPixel {
  lp::Vec2i pixel;
  long samples;  // enough for ~2000 lamp samples, i.e. a standard error near 2%
};

TEST(VeachBidirHighlight, PixelMeansEqualTheQuadratureOfTheMirroredLamp) {
  LP_REQUIRE_SHARED();
  const lptest::Reference ref = lptest::loadReference("veach-bidir-bdpt-2048spp");
  auto quadratureScene = lp::loadScene(benchFile(), {{"integrator", "path"}});
  for (const HighlightPixel& h : {HighlightPixel{{148, 146}, 1000000}, HighlightPixel{{149, 146}, 5000000}}) {
    const lp::Vec2i& p = h.pixel;
    const PixelQuadrature q = reflectedEmission(*quadratureScene, p, 400);
    ASSERT_TRUE(q.onlyGlass) << p.x << "," << p.y << " must see only the glass egg for maxDepth 2 to isolate the path";
    ASSERT_GT(q.lampFraction, 0.001) << "the lamp's mirror image must fall into pixel " << p.x << "," << p.y;
    std::cout << "pixel " << p.x << "," << p.y << ": quadrature (400 x 400) " << q.value.x << " " << q.value.y << " "
              << q.value.z << ", lamp covers " << 100 * q.lampFraction << "% of the pixel; Mitsuba's reference (all "
              << "depths) " << ref.full.at(p.x, p.y, 0) << " (halves " << ref.halfA.at(p.x, p.y, 0) << ", "
              << ref.halfB.at(p.x, p.y, 0) << ")\n";
    for (const std::string integrator : {"path", "bdpt"}) {
      auto scene = lp::loadScene(benchFile(), {{"integrator", integrator}, {"maxDepth", "2"}});
      const PixelEstimate e = monteCarlo(*scene, p, h.samples);
      std::cout << "  " << integrator << ", " << h.samples << " samples: " << e.mean.x << " " << e.mean.y << " "
                << e.mean.z << " +- " << e.standardError.x << " " << e.standardError.y << " " << e.standardError.z
                << " (" << e.lampHits << " samples reached the lamp)\n";
      for (int c = 0; c < 3; ++c)
        EXPECT_LE(std::abs(e.mean[c] - q.value[c]), 4 * e.standardError[c])
            << integrator << " pixel " << p.x << "," << p.y << " channel " << c << ": " << e.mean[c]
            << " vs quadrature " << q.value[c];
      // The check has teeth: the tolerance stays under 10% of the value.
      EXPECT_LT(4 * e.standardError.x, 0.1 * q.value.x) << integrator << " pixel " << p.x << "," << p.y;
    }
  }
}

}  // namespace
