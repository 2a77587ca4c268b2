// The chi-square machinery itself: it must accept a correct sampler and reject wrong ones.
#include "core/math/warp.h"
#include "stat/common/chi2.h"
#include <gtest/gtest.h>

using namespace lp;
using namespace lptest;

namespace {

DirectionSampler cosineSampler(std::function<double(const Vec3&)> pdf) {
  DirectionSampler s;
  s.sample = [](const Point2& u, float, Vec3& dir, bool& isDelta) {
    dir = warp::squareToCosineHemisphere(u);
    isDelta = false;
    return true;
  };
  s.pdf = std::move(pdf);
  return s;
}

TEST(Chi2, AcceptsCorrectPdf) {
  Chi2Options opts;
  opts.sampleCount = 200000;
  const Chi2Result r = chi2Test(cosineSampler([](const Vec3& v) { return double(warp::squareToCosineHemispherePdf(v)); }), opts);
  EXPECT_TRUE(r.passed) << r.report;
  EXPECT_NEAR(r.pdfIntegral, 1.0, 1e-6);
}

TEST(Chi2, RejectsWrongShape) {
  Chi2Options opts;
  opts.sampleCount = 200000;
  const Chi2Result r = chi2Test(cosineSampler([](const Vec3& v) { return double(warp::squareToUniformHemispherePdf(v)); }), opts);
  EXPECT_FALSE(r.passed) << r.report;
}

TEST(Chi2, RejectsWrongNormalisationThroughTheUnbinnedCell) {
  // Shape right, but the pdf claims only 90% of the samples: the missing 10% must be noticed.
  Chi2Options opts;
  opts.sampleCount = 200000;
  const Chi2Result r =
      chi2Test(cosineSampler([](const Vec3& v) { return 0.9 * warp::squareToCosineHemispherePdf(v); }), opts);
  EXPECT_FALSE(r.passed) << r.report;
  EXPECT_NEAR(r.pdfIntegral, 0.9, 1e-6);
}

TEST(Chi2, DeltaSamplesAreCountedSeparately) {
  // Half the samples are a delta lobe; the smooth half has density 0.5 * cos / pi.
  DirectionSampler s;
  s.sample = [](const Point2& u, float uLobe, Vec3& dir, bool& isDelta) {
    isDelta = uLobe < 0.5f;
    dir = isDelta ? Vec3(0, 0, 1) : warp::squareToCosineHemisphere(u);
    return true;
  };
  s.pdf = [](const Vec3& v) { return 0.5 * warp::squareToCosineHemispherePdf(v); };
  Chi2Options opts;
  opts.sampleCount = 200000;
  const Chi2Result r = chi2Test(s, opts);
  EXPECT_TRUE(r.passed) << r.report;
  EXPECT_NEAR(r.deltaFraction, 0.5, 0.01);
}

TEST(Chi2, NarrowLobeIsIntegrated) {
  // A uniform cone of half-angle 3 degrees: the quadrature must find its full mass.
  const float cosMax = std::cos(3.f * Pi / 180.f);
  const double integral = integrateOverSphere(
      [cosMax](const Vec3& v) { return v.z >= cosMax ? double(warp::squareToUniformConePdf(cosMax)) : 0.0; },
      Chi2Options());
  EXPECT_NEAR(integral, 1.0, 2e-3);
}

}  // namespace
