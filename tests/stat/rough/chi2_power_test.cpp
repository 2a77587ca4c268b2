// Power of the chi-square test on narrow lobes. With the default cells (10 rows uniform in
// cos theta x 20 in phi) a lobe of alpha 0.05 lies in a few cells, so a sampler of the wrong
// roughness can pass. Cells aligned to the lobe (Chi2Options::cellAxis / cellCosEdge, set by
// lobeAlignedCells: pole on the mirror direction, rows equiprobable for a GGX lobe of the given
// width) resolve it. The test: sample() of roughconductor with alpha 0.055 against pdf() of alpha
// 0.05 must be rejected, for GGX and Beckmann, in both transport modes and at several incident
// angles, and the true sampler must pass with exactly the same options.
//
// Numbers (100000 samples; p-values as printed by this test):
//   default cells, wrong sampler at normal incidence: GGX p = 6e-10 (its heavy tail crosses the
//     row edges in numbers), Beckmann p = 0.92: accepted, the default layout is blind to it;
//   aligned cells, wrong sampler: p below 1e-100 for every distribution, angle and mode;
//   aligned cells, true sampler: p from 0.0024 to 0.96 (the Sidak-corrected threshold is 3.9e-4;
//     with a million samples the lowest case, GGX at normal incidence, gave 0.11, 0.45 and 0.20
//     over three seeds).
#include "core/bsdf/fresnel.h"
#include "rough_helpers.h"
#include <iostream>

using namespace lp;
using namespace lptest;
using namespace roughtest;

namespace {

constexpr float kAlpha = 0.05f, kWrongAlpha = 0.055f;
const char* const kDistributions[] = {"ggx", "beckmann"};
const float kCosines[] = {1.f, 0.7f, 0.3f};
const TransportMode kModes[] = {TransportMode::Radiance, TransportMode::Importance};
// Sidak correction over every chi-square test in this file: 2 distributions x 3 angles x 2 modes
// x 2 samplers, plus the default-cell runs.
constexpr int kTests = 26;

std::shared_ptr<const BSDF> conductor(const char* distribution, float alpha) {
  Properties p;
  p.setString("distribution", distribution);
  p.setFloat("alpha", alpha);
  p.setString("material", "Cu");
  return makeBSDF("roughconductor", p);
}

// sample() of one BSDF with pdf() of another.
DirectionSampler mixed(const BSDF& sampling, const BSDF& density, const SurfaceInteraction& si, const Vec3& wi,
                       TransportMode mode) {
  DirectionSampler s = bsdfSampler(sampling, si, wi, mode);
  s.pdf = bsdfSampler(density, si, wi, mode).pdf;
  return s;
}

Chi2Options alignedOptions(const Vec3& wi, uint64_t seed) {
  Chi2Options opts;
  opts.cosThetaBins = 20;
  opts.phiBins = 20;
  opts.sampleCount = 100000;
  opts.testCount = kTests;
  opts.seed = seed;
  return lobeAlignedCells(opts, reflect(wi), kAlpha);
}

const char* name(TransportMode m) { return m == TransportMode::Radiance ? "radiance" : "importance"; }

TEST(Chi2Power, DefaultCellsForTheRecord) {
  // Not an assertion: the reason for the aligned cells, printed for the record.
  const SurfaceInteraction si = makeTestInteraction();
  for (const char* d : kDistributions) {
    const auto right = conductor(d, kAlpha), wrong = conductor(d, kWrongAlpha);
    Chi2Options opts;
    opts.sampleCount = 100000;
    opts.testCount = kTests;
    const Chi2Result r = chi2Test(mixed(*wrong, *right, si, Vec3(0, 0, 1), TransportMode::Radiance), opts);
    std::cout << "default cells, " << d << " alpha " << kWrongAlpha << " sampler against the alpha " << kAlpha
              << " pdf at normal incidence: p-value " << r.pValue << "\n";
  }
}

TEST(Chi2Power, AlignedCellsRejectTheWrongRoughness) {
  const SurfaceInteraction si = makeTestInteraction();
  uint64_t seed = 100;
  for (const char* d : kDistributions) {
    const auto right = conductor(d, kAlpha), wrong = conductor(d, kWrongAlpha);
    for (float c : kCosines)
      for (TransportMode m : kModes) {
        const Vec3 wi = directionFromCos(c);
        const Chi2Result r = chi2Test(mixed(*wrong, *right, si, wi, m), alignedOptions(wi, seed++));
        EXPECT_FALSE(r.passed) << d << " cos_i " << c << " " << name(m) << ": the alpha " << kWrongAlpha
                               << " sampler was accepted\n" << r.report;
        std::cout << "aligned cells, wrong " << d << " sampler, cos_i " << c << " " << name(m) << ": p-value "
                  << r.pValue << "\n";
      }
  }
}

TEST(Chi2Power, AlignedCellsAcceptTheTrueSampler) {
  const SurfaceInteraction si = makeTestInteraction();
  uint64_t seed = 200;
  for (const char* d : kDistributions) {
    const auto right = conductor(d, kAlpha);
    for (float c : kCosines)
      for (TransportMode m : kModes) {
        const Vec3 wi = directionFromCos(c);
        const Chi2Result r = chi2Test(bsdfSampler(*right, si, wi, m), alignedOptions(wi, seed++));
        EXPECT_TRUE(r.passed) << d << " cos_i " << c << " " << name(m) << "\n" << r.report;
        EXPECT_NEAR(r.pdfIntegral, 1.0 - r.failedFraction, 0.01) << d << " cos_i " << c;
        std::cout << "aligned cells, true " << d << " sampler, cos_i " << c << " " << name(m) << ": p-value "
                  << r.pValue << "\n";
      }
  }
}

// The aligned layout only regroups the sphere: its cells still tile it exactly, so smooth
// densities over the whole sphere integrate to 1 over them (no kinks, so to the quadrature's
// tolerance).
TEST(Chi2Power, AlignedCellsTileTheSphere) {
  const Chi2Options opts = lobeAlignedCells(Chi2Options(), glm::normalize(Vec3(0.4f, -0.3f, 0.8f)), kAlpha);
  const double uniform = integrateOverSphere([](const Vec3&) { return double(Inv4Pi); }, opts);
  const double tilted = integrateOverSphere([](const Vec3& v) { return (1.0 + 0.8 * v.x) * Inv4Pi; }, opts);
  EXPECT_NEAR(uniform, 1.0, 1e-6);
  EXPECT_NEAR(tilted, 1.0, 1e-6);
}

}  // namespace
