// Shared helpers of the BSDF statistical tests: building BSDF plugins by name and the checks
// every test repeats (chi-square at several angles and modes, sample weights, energy).
#pragma once
#include "core/bsdf/bsdf.h"
#include "core/math/rng.h"
#include "core/math/warp.h"
#include "core/plugin/plugin.h"
#include "stat/common/chi2.h"
#include <gtest/gtest.h>
#include <memory>

namespace lptest {

inline std::shared_ptr<const lp::BSDF> makeBSDF(const std::string& name, const lp::Properties& props = lp::Properties()) {
  lp::Properties p = props;
  p.setPluginType(name);
  auto obj = lp::PluginRegistry::instance().create(lp::ObjectKind::BSDF, name, p);
  auto bsdf = std::dynamic_pointer_cast<const lp::BSDF>(obj);
  if (!bsdf) throw std::runtime_error("plugin " + name + " did not create a BSDF");
  return bsdf;
}

// Number of chi2 tests in this executable, for the Sidak correction (an upper bound is fine).
constexpr int kChi2TestsInSuite = 200;

// Chi-square test of sample() against pdf() at cos(theta_i) = cosThetaI in one transport mode.
inline void expectChi2(const lp::BSDF& bsdf, float cosThetaI, lp::TransportMode mode, int64_t samples = 200000,
                       uint64_t seed = 1) {
  const lp::SurfaceInteraction si = makeTestInteraction();
  const lp::Vec3 wi = directionFromCos(cosThetaI);
  Chi2Options opts;
  opts.sampleCount = samples;
  opts.testCount = kChi2TestsInSuite;
  opts.seed = seed;
  const Chi2Result r = chi2Test(bsdfSampler(bsdf, si, wi, mode), opts);
  EXPECT_TRUE(r.passed) << bsdf.toString() << " cos(theta_i) " << cosThetaI << " mode "
                        << (mode == lp::TransportMode::Radiance ? "radiance" : "importance") << "\n" << r.report;
  EXPECT_LE(r.pdfIntegral, 1.0 + 1e-3) << r.report;
}

inline void expectWeightsConsistent(const lp::BSDF& bsdf, float cosThetaI, lp::TransportMode mode) {
  const WeightCheckResult w =
      checkSampleWeights(bsdf, makeTestInteraction(), directionFromCos(cosThetaI), mode, 20000);
  EXPECT_EQ(w.failures, 0) << bsdf.toString() << " cos(theta_i) " << cosThetaI << ": " << w.firstFailure;
}

// Monte Carlo estimate of the directional albedo integral f(wi, wo) |cos wo| dwo by sampling
// wo uniformly on the sphere (independent of the BSDF's own sampler). Also returns the standard error.
struct AlbedoEstimate {
  lp::Spectrum mean{0.f}, stdError{0.f};
};
inline AlbedoEstimate uniformAlbedo(const lp::BSDF& bsdf, float cosThetaI, lp::TransportMode mode, int64_t n,
                                    uint64_t seed = 3) {
  const lp::SurfaceInteraction si = makeTestInteraction();
  const lp::Vec3 wi = directionFromCos(cosThetaI);
  lp::PCG32 rng(seed, 99);
  lp::Vec3d sum(0.0), sum2(0.0);
  for (int64_t i = 0; i < n; ++i) {
    const lp::Vec3 wo = lp::warp::squareToUniformSphere(lp::Point2(rng.nextFloat(), rng.nextFloat()));
    const lp::Vec3d v = lp::Vec3d(bsdf.eval(si, wi, wo, mode) * std::abs(wo.z)) / double(lp::warp::squareToUniformSpherePdf());
    sum += v;
    sum2 += v * v;
  }
  AlbedoEstimate e;
  const lp::Vec3d mean = sum / double(n);
  e.mean = lp::Spectrum(mean);
  e.stdError = lp::Spectrum(glm::sqrt(glm::max(sum2 / double(n) - mean * mean, lp::Vec3d(0.0)) / double(n)));
  return e;
}

// Same integral estimated with the BSDF's own sampler: the mean sample weight. Includes delta lobes.
inline AlbedoEstimate sampledAlbedo(const lp::BSDF& bsdf, float cosThetaI, lp::TransportMode mode, int64_t n,
                                    uint64_t seed = 5) {
  const lp::SurfaceInteraction si = makeTestInteraction();
  const lp::Vec3 wi = directionFromCos(cosThetaI);
  lp::PCG32 rng(seed, 77);
  lp::Vec3d sum(0.0), sum2(0.0);
  for (int64_t i = 0; i < n; ++i) {
    lp::BSDFSample s;
    const lp::Point2 u(rng.nextFloat(), rng.nextFloat());
    if (!bsdf.sample(si, wi, rng.nextFloat(), u, mode, s)) continue;
    const lp::Vec3d v(s.weight);
    sum += v;
    sum2 += v * v;
  }
  AlbedoEstimate e;
  const lp::Vec3d mean = sum / double(n);
  e.mean = lp::Spectrum(mean);
  e.stdError = lp::Spectrum(glm::sqrt(glm::max(sum2 / double(n) - mean * mean, lp::Vec3d(0.0)) / double(n)));
  return e;
}

}  // namespace lptest
