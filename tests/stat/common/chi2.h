// Statistical checks of direction samplers (BSDFs, emitters) for the tests in tests/stat/.
//
// Use: add ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp to the SOURCES of your lp_add_test()
// and #include "stat/common/chi2.h". Then either wrap a BSDF,
//
//   lptest::DirectionSampler s = lptest::bsdfSampler(*bsdf, si, wi, lp::TransportMode::Radiance);
//   lptest::Chi2Result r = lptest::chi2Test(s, opts);   // opts.testCount = number of chi2 tests
//   EXPECT_TRUE(r.passed) << r.report;
//   EXPECT_LE(r.pdfIntegral, 1.0 + 1e-3);
//
// or fill DirectionSampler's two functions for any other sampler.
//
// What chi2Test does: draws opts.sampleCount directions with independent uniform numbers, bins
// them on the sphere in (cos theta, phi) cells, and compares the counts with the expected counts
// N * integral of pdf() over each cell (nested adaptive Simpson quadrature). Samples of a delta
// lobe and failed samples are not binned: they go into one extra "not binned" cell whose
// expected count is N * (1 - integral of pdf over the sphere), so a pdf() that disagrees with the
// share of smooth samples fails too. Cells with expected counts below opts.minExpected are pooled
// (smallest first) until the pool reaches it. The statistic sum (O - E)^2 / E is compared with
// the chi-squared distribution (Boost.Math); the test passes when the p-value is at least the
// Sidak-corrected significance 1 - (1 - alpha)^(1 / testCount). A sample in a cell whose expected
// count is 0 fails at once.
#pragma once
#include "core/bsdf/bsdf.h"
#include <cstdint>
#include <functional>
#include <string>

namespace lptest {

struct DirectionSampler {
  // Draws one direction from two uniform numbers for the direction and one for the lobe. Returns
  // false when no direction was produced; sets isDelta for a sample of a delta lobe.
  std::function<bool(const lp::Point2& u, float uLobe, lp::Vec3& dir, bool& isDelta)> sample;
  // Solid-angle density of the non-delta samples (over all samples, delta ones included).
  std::function<double(const lp::Vec3& dir)> pdf;
};

struct Chi2Options {
  int cosThetaBins = 10;
  int phiBins = 20;
  int64_t sampleCount = 500000;
  double minExpected = 5.0;
  double significance = 0.01;  // before the Sidak correction
  int testCount = 1;           // how many chi2 tests the suite runs (for the Sidak correction)
  uint64_t seed = 1;
  // Quadrature: every cell is first split into initialSplits^2 pieces (so narrow lobes are seen),
  // then refined adaptively to relative/absolute tolerance.
  int initialSplits = 8;
  double integrationTolerance = 1e-7;
  // Cell layout. By default the pole of the (cos theta, phi) cells is +z, the BSDF's normal, and
  // the rows are uniform in cos theta. A narrow lobe then falls into a few cells, where a
  // sampler of the wrong width need not show (chi2_power_test.cpp: a Beckmann lobe of alpha 0.05
  // sampled with alpha 0.055 passes). For such lobes, put the pole on the lobe's axis
  // (cellAxis, unit length, in the same frame as the directions) and give the row edges with
  // cellCosEdge: an increasing map of [0, 1] onto [-1, 1] (cellCosEdge(0) = -1, (1) = 1); row r
  // spans the cosines to the axis from cellCosEdge(r / rows) to cellCosEdge((r + 1) / rows).
  // The expected counts are integrals of pdf() over whatever cells these define, so the layout
  // changes only the power of the test, never its validity. lobeAlignedCells() sets both.
  lp::Vec3 cellAxis{0.f, 0.f, 1.f};
  std::function<double(double)> cellCosEdge;
};

// Options with cells aligned to a lobe about `axis` of angular scale `width` (for a microfacet
// lobe: its roughness alpha). The rows are uniform in x = tau / (width^2 + tau), tau = tan^2 of
// half the angle to the axis: for a GGX lobe about the normal seen from the normal (wo = 2 (wi.h)
// h - wi with wi = axis = +z, so tau = tan^2 theta_h) x is exactly the CDF of the sampled
// normals (Walter et al. 2007, eq. 35), so every row expects the same count.
Chi2Options lobeAlignedCells(Chi2Options opts, const lp::Vec3& axis, double width);

struct Chi2Result {
  bool passed = false;
  double pValue = 0.0, statistic = 0.0, threshold = 0.0;
  int degreesOfFreedom = 0;
  double pdfIntegral = 0.0;      // integral of pdf() over the sphere (should be <= 1)
  double deltaFraction = 0.0;    // share of samples from delta lobes
  double failedFraction = 0.0;   // share of sample() calls that returned false
  std::string report;            // a readable summary (observed and expected tables on failure)
};

Chi2Result chi2Test(const DirectionSampler& sampler, const Chi2Options& opts);

// Integral of pdf() over the sphere with the same quadrature chi2Test uses.
double integrateOverSphere(const std::function<double(const lp::Vec3&)>& f, const Chi2Options& opts);

// A BSDF's sample()/pdf() at a fixed incident direction (local frame, as the BSDF sees it).
DirectionSampler bsdfSampler(const lp::BSDF& bsdf, const lp::SurfaceInteraction& si, const lp::Vec3& wi,
                             lp::TransportMode mode);

// Checks, for `count` samples, that every non-delta sample has weight == eval * |cos wo| / pdf and
// sample.pdf == pdf() to relative `tolerance`, and that eval() and pdf() are 0 for delta samples.
struct WeightCheckResult {
  int64_t checked = 0, failures = 0, deltaSamples = 0;
  std::string firstFailure;
};
WeightCheckResult checkSampleWeights(const lp::BSDF& bsdf, const lp::SurfaceInteraction& si, const lp::Vec3& wi,
                                     lp::TransportMode mode, int64_t count = 20000, uint64_t seed = 7,
                                     double tolerance = 1e-4);

// A hit with the identity shading frame, ng = (0, 0, 1), at uv (u, v): for testing BSDFs in isolation.
lp::SurfaceInteraction makeTestInteraction(const lp::Point2& uv = lp::Point2(0.5f));

// A hit whose geometric normal is tilted by `tiltDegrees` against the shading normal (as on an
// interpolated-normal mesh), in a shading frame that is not the world frame: ns = the unit vector
// along (0.3, -0.2, 0.9), ng = cos(tilt) ns + sin(tilt) (cos 0.7 s + sin 0.7 t), dpdu = s and
// dpdv = t of the shading frame. Local directions are still in the shading frame (ns = +z), so
// only the importance-mode shading-normal correction (and bumpmap's tangents) see the tilt.
lp::SurfaceInteraction makeTiltedInteraction(float tiltDegrees = 25.f, const lp::Point2& uv = lp::Point2(0.5f));

// Uniform direction with the given cos(theta) and phi.
lp::Vec3 directionFromCos(float cosTheta, float phi = 0.3f);

}  // namespace lptest
