// roughplastic's diffuse transmittance through a GGX interface, against a Monte Carlo estimate
// written out here from Walter et al. 2007 (independent of src/core/bsdf), and against the
// values of Mitsuba 0.6's precomputed data file data/microfacet/ggx.dat.
//
// Why: living-room-2 rendered 0.28% darker than Mitsuba's path reference. Its "WhitePaint"
// (21 shapes) is a nonlinear roughplastic with GGX alpha 0.15 and diffuse reflectance 1, whose
// diffuse layer is divided by 1 - Fdr_int, Fdr_int = 1 - T_diff(interior). Mitsuba's table has
// T_diff(interior) 0.36% low for GGX (0.40488 against 0.40636 at alpha 0.15), so its WhitePaint
// reflects 0.37% more per bounce, and the difference grows with path length (0.06% with
// maxDepth 2, 0.29% with 33). Scaling our interior value to Mitsuba's in an experiment brought
// living-room-2 from 0.9972 to 0.9994 of Mitsuba's mean (docs/pcbpt.md). The estimate below sides
// with ours.
//
// T(wi) = int (|i.m| / |i.n|) (1 - F(i.m)) G1(i, m) G1(o, m) D(m) dm (Walter et al. eqs. 21, 23,
// 34: separable Smith masking), o the refraction of i about m; T_diff = 2 int_0^1 T(mu) mu dmu, so
// wi is drawn cosine-weighted and m from D(m) cos(theta_m) (eq. 35 for GGX).
#include "core/bsdf/rough_transmittance.h"
#include "core/math/rng.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

namespace {

struct Estimate {
  double mean = 0, stdError = 0;
};

// n1: IOR on the light's side, n2: on the far side.
Estimate ggxDiffuseTransmittance(double alpha, double n1, double n2, int samples, uint64_t seed) {
  const double eta = n1 / n2, a2 = alpha * alpha;
  auto G1 = [&](double cosTheta) {  // GGX Smith masking (Walter et al. eq. 34), cosTheta > 0
    const double tan2 = (1.0 - cosTheta * cosTheta) / (cosTheta * cosTheta);
    return 2.0 / (1.0 + std::sqrt(1.0 + a2 * tan2));
  };
  lp::PCG32 rng(seed, 3);
  double sum = 0, sum2 = 0;
  for (int k = 0; k < samples; ++k) {
    const double mu = std::sqrt(double(rng.nextFloat()));
    const double ix = std::sqrt(std::max(0.0, 1.0 - mu * mu)), iz = mu;  // i in the xz-plane
    const double u = rng.nextFloat(), phi = 2.0 * M_PI * rng.nextFloat();
    const double tan2m = a2 * u / (1.0 - u), cm = 1.0 / std::sqrt(1.0 + tan2m), sm = std::sqrt(1.0 - cm * cm);
    const double mx = sm * std::cos(phi), mz = cm;  // m's y component does not enter: i.y = 0
    const double ci = ix * mx + iz * mz;
    double w = 0;
    const double sin2t = eta * eta * (1.0 - ci * ci);
    if (ci > 0 && sin2t < 1.0) {
      const double ct = std::sqrt(1.0 - sin2t);
      const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct), rp = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct);
      const double F = 0.5 * (rs * rs + rp * rp);
      const double oz = -eta * iz + (eta * ci - ct) * mz;  // refracted direction, z component
      if (oz < 0) w = ci * (1.0 - F) * G1(iz) * G1(-oz) / (iz * cm);
    }
    sum += w;
    sum2 += w * w;
  }
  const double mean = sum / samples;
  return {mean, std::sqrt(std::max(0.0, sum2 / samples - mean * mean) / samples)};
}

struct Case {
  float alpha;
  bool interior;     // light arriving from the dense side (eta = 1 / 1.5)
  double mitsuba;    // data/microfacet/ggx.dat at eta 1.5, interpolated as Mitsuba's rtrans.h does
  bool mitsubaAgrees;
};

TEST(GgxDiffuseTransmittance, AgreesWithIndependentMonteCarloWhereMitsubasTableDoesNot) {
  const Case cases[] = {{0.15f, true, 0.40488, false},
                        {0.10f, true, 0.40426, false},
                        {0.15f, false, 0.91431, true},
                        {0.10f, false, 0.91330, true}};
  for (const Case& c : cases) {
    const float eta = c.interior ? 1.f / 1.5f : 1.5f;  // far side / light side
    const Estimate mc = c.interior ? ggxDiffuseTransmittance(c.alpha, 1.5, 1.0, 16000000, 7)
                                   : ggxDiffuseTransmittance(c.alpha, 1.0, 1.5, 4000000, 8);
    const double ours = lp::roughDiffuseTransmittance(lp::MicrofacetDistribution(lp::MicrofacetType::GGX, c.alpha, c.alpha), eta);
    const std::string what = std::string(c.interior ? "interior" : "exterior") + " alpha " + std::to_string(c.alpha);
    // Ours: within 4 standard errors plus the quadrature's stated 3e-4 (rough_transmittance.h).
    EXPECT_NEAR(ours, mc.mean, 4.0 * mc.stdError + 3e-4) << what << ": ours " << ours << ", Monte Carlo " << mc.mean;
    // Mitsuba's value: the test's power to tell them apart (measured: interior 0.0015 low, over
    // 10 standard errors of this estimate; exterior within 2).
    const double z = (c.mitsuba - mc.mean) / mc.stdError;
    std::printf("%s: Monte Carlo %.5f +- %.5f, ours %.5f, Mitsuba %.5f (z = %.1f)\n", what.c_str(), mc.mean,
                mc.stdError, ours, c.mitsuba, z);
    if (c.mitsubaAgrees)
      EXPECT_LT(std::abs(z), 4.0) << what << ": Mitsuba " << c.mitsuba << ", Monte Carlo " << mc.mean;
    else
      EXPECT_LT(z, -8.0) << what << ": Mitsuba " << c.mitsuba << ", Monte Carlo " << mc.mean << " +- " << mc.stdError;
  }
}

}  // namespace
