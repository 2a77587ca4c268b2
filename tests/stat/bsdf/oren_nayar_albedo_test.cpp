// roughdiffuse (Oren-Nayar) pinned to the paper, and the energy bound of
// plastic_roughdiffuse_test.cpp (EnergyAtMostOne: 1.03 at cos_i 0.1, rho 1) derived instead of
// measured.
//
// M. Oren, S. K. Nayar, "Generalization of Lambert's Reflectance Model", SIGGRAPH 1994, with
// alpha = max(theta_i, theta_o), beta = min(...), dphi = phi_o - phi_i and sigma the standard
// deviation of the facet slope angle (sigma = alpha_param / sqrt(2), Mitsuba 0.6's convention):
//   full model (L1 + L2 over E0 cos theta_i):
//     f = rho / pi [C1 + cos(dphi) C2 tan(beta) + (1 - |cos dphi|) C3 tan((alpha + beta) / 2)]
//       + 0.17 rho^2 / pi  sigma^2 / (sigma^2 + 0.13) [1 - cos(dphi) (2 beta / pi)^2],
//     C1 = 1 - 0.5 sigma^2 / (sigma^2 + 0.33),
//     C2 = 0.45 sigma^2 / (sigma^2 + 0.09) sin(alpha)                       if cos(dphi) >= 0,
//          0.45 sigma^2 / (sigma^2 + 0.09) (sin(alpha) - (2 beta / pi)^3)   otherwise,
//     C3 = 0.125 sigma^2 / (sigma^2 + 0.09) (4 alpha beta / pi^2)^2;
//   qualitative model: f = rho / pi [A + B max(0, cos dphi) sin(alpha) tan(beta)], A = C1,
//     B = 0.45 sigma^2 / (sigma^2 + 0.09).
//
// The qualitative model's albedo in closed form (derived here; the paper gives none): the phi
// integral of max(0, cos dphi) is 2, and for theta_o < theta_i the theta_o integral of
// sin(alpha) tan(beta) cos sin is sin(theta_i) (theta_i / 2 - sin(2 theta_i) / 4), for theta_o >
// theta_i it is tan(theta_i) (1 - sin^3 theta_i) / 3, so
//   a(theta_i) = rho [A + (2 B / pi) (sin t (t / 2 - sin 2t / 4) + tan t (1 - sin^3 t) / 3)],  t = theta_i.
// It grows towards grazing incidence, where it tends to rho (A + B / 2); over sigma that peaks at
// sigma^2 = 0.0394 (d/ds of -0.5 s / (s + 0.33) + 0.225 s / (s + 0.09) vanishes where
// (s + 0.33) / (s + 0.09) = sqrt(0.165 / 0.02025)) with a = 1.01518 rho: the model returns up to
// 1.52% more than it receives, for every roughness and angle.
// The full model has no closed form; its albedo is computed by quadrature (after pinning eval to
// the formulas above; rho = 1, where the inter-reflection term is largest) and printed. On the
// grid of EnergyAtMostOne (alpha 0.2, 0.5, 1; cos_i 0.9, 0.5, 0.1) the largest values are 1.0207
// (alpha 0.5, cos_i 0.1) and, away from grazing, 1.0017 (alpha 0.2, cos_i 0.5); over the wider
// grid here 1.0266 (alpha 0.3, cos_i 0.1). So the 1.03 bound at cos_i 0.1 holds for both models,
// derived; the bound of 1 that EnergyAtMostOne keeps for cos_i >= 0.2 is exceeded by the model
// itself by 0.17% at alpha 0.2, cos_i 0.5, and holds there only within its 4-sigma margin.
//
// Broken variant this rejects: the qualitative model with B = 0.5 sigma^2 / (sigma^2 + 0.09)
// instead of 0.45. It still passes the existing chi-square, weight, reciprocity, limit and energy
// tests of roughdiffuse; here the point values failed against the paper and the albedo printed
// "alpha 0.05 cos_i 0.5: quadrature 1.00016 but the closed form 0.999951".
#include "bsdf_helpers.h"
#include "stat/common/sphere_quadrature.h"
#include <iostream>

using namespace lp;
using namespace lptest;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct OrenNayar {
  double rho, sigma2;
  bool qualitative;

  double operator()(const Vec3& wi, const Vec3& wo) const {
    if (wi.z <= 0.f || wo.z <= 0.f) return 0.0;
    const double ti = std::acos(std::min(1.0, double(wi.z))), to = std::acos(std::min(1.0, double(wo.z)));
    const double si = std::hypot(double(wi.x), double(wi.y)), so = std::hypot(double(wo.x), double(wo.y));
    const double cosDphi = si > 0 && so > 0 ? (double(wi.x) * wo.x + double(wi.y) * wo.y) / (si * so) : 0.0;
    const double alpha = std::max(ti, to), beta = std::min(ti, to);
    const double A = 1.0 - 0.5 * sigma2 / (sigma2 + 0.33), B = 0.45 * sigma2 / (sigma2 + 0.09);
    if (qualitative) return rho / kPi * (A + B * std::max(0.0, cosDphi) * std::sin(alpha) * std::tan(beta));
    const double c2 = cosDphi >= 0 ? B * std::sin(alpha) : B * (std::sin(alpha) - std::pow(2 * beta / kPi, 3));
    const double c3 = 0.125 * sigma2 / (sigma2 + 0.09) * std::pow(4 * alpha * beta / (kPi * kPi), 2);
    const double l1 = A + cosDphi * c2 * std::tan(beta) + (1 - std::abs(cosDphi)) * c3 * std::tan(0.5 * (alpha + beta));
    const double l2 = 0.17 * sigma2 / (sigma2 + 0.13) * (1 - cosDphi * std::pow(2 * beta / kPi, 2));
    return rho / kPi * l1 + rho * rho / kPi * l2;
  }

  // The closed form above.
  double qualitativeAlbedo(double cosI) const {
    const double t = std::acos(cosI), s = std::sin(t);
    const double A = 1.0 - 0.5 * sigma2 / (sigma2 + 0.33), B = 0.45 * sigma2 / (sigma2 + 0.09);
    return rho * (A + 2 * B / kPi * (s * (t / 2 - std::sin(2 * t) / 4) + std::tan(t) * (1 - s * s * s) / 3));
  }
};

std::shared_ptr<const BSDF> roughDiffuse(double alpha, double rho, bool fast) {
  Properties p;
  p.setFloat("alpha", alpha);
  p.setFloat("reflectance", rho);
  p.setBool("useFastApprox", fast);
  p.setBool("ensureEnergyConservation", false);  // rho = 1 as given
  return makeBSDF("roughdiffuse", p);
}

// Rows uniform in cos theta (width 1). The integrand has kinks (theta_o = theta_i; and in phi
// where cos dphi changes sign), which limit the trapezoid and Gauss rules to algebraic
// convergence: at this resolution the rule and the one of twice its resolution agree to 1e-5.
const SphereRule kRule{32, 8, 8, 256}, kFineRule = kRule.doubled();
constexpr double kQuadratureTolerance = 1e-5;

double albedoByQuadrature(const BSDF& b, float cosI, const SphereRule& rule = kRule) {
  const SurfaceInteraction si = makeTestInteraction();
  const Vec3 wi = directionFromCos(cosI);
  return integrateSphere(
      [&](const Vec3& wo) { return double(b.eval(si, wi, wo, TransportMode::Radiance).x) * std::max(0.f, wo.z); },
      Vec3(0, 0, 1), 1.0, rule);
}

const double kAlphas[] = {0.05, 0.2, 0.5, 1.0};

// Float evaluation with acos, tan and pow of float arguments: a few ulps, relative 1e-6; 1e-5
// leaves a margin, where a wrong coefficient is off by 1e-2.
TEST(OrenNayarReference, EvalMatchesThePaper) {
  for (bool fast : {false, true})
    for (double alpha : kAlphas) {
      const auto b = roughDiffuse(alpha, 0.7, fast);
      const OrenNayar on{0.7, alpha * alpha / 2, fast};
      const SurfaceInteraction si = makeTestInteraction();
      PCG32 rng(9, 9);
      for (int i = 0; i < 2000; ++i) {
        const Vec3 wi = warp::squareToUniformHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
        const Vec3 wo = warp::squareToUniformHemisphere(Point2(rng.nextFloat(), rng.nextFloat()));
        if (wi.z < 1e-3f || wo.z < 1e-3f) continue;
        const double expected = on(wi, wo);
        ASSERT_NEAR(b->eval(si, wi, wo, TransportMode::Radiance).x, expected, 1e-5 * expected)
            << (fast ? "qualitative" : "full") << " alpha " << alpha << " wi.z " << wi.z << " wo.z " << wo.z;
      }
    }
}

// Tolerance 1e-4: the quadrature's 1e-5 (checked) and the float eval's 1e-6, with a margin.
TEST(OrenNayarReference, QualitativeAlbedoHasItsClosedForm) {
  double largestGap = 0.0;
  for (double alpha : kAlphas) {
    const auto b = roughDiffuse(alpha, 1.0, true);
    const OrenNayar on{1.0, alpha * alpha / 2, true};
    for (float c : {0.95f, 0.5f, 0.1f, 0.02f}) {
      const double q = albedoByQuadrature(*b, c);
      largestGap = std::max(largestGap, std::abs(q - on.qualitativeAlbedo(c)));
      EXPECT_NEAR(q, albedoByQuadrature(*b, c, kFineRule), kQuadratureTolerance) << "quadrature converged";
      EXPECT_NEAR(q, on.qualitativeAlbedo(c), 1e-4)
          << "alpha " << alpha << " cos_i " << c << ": quadrature " << q << " but the closed form "
          << on.qualitativeAlbedo(c);
    }
  }
  std::cout << "qualitative model: largest |quadrature - closed form| " << largestGap << "\n";
  // The supremum over roughness and angle: rho (A + B / 2) at sigma^2 = 0.0394.
  const double s = 0.0394, sup = 1.0 - 0.5 * s / (s + 0.33) + 0.225 * s / (s + 0.09);
  EXPECT_NEAR(sup, 1.01518, 1e-5);
  for (double s2 = 0.0; s2 < 2.0; s2 += 0.001)
    for (double c = 1e-6; c <= 1.0; c += 0.01)
      ASSERT_LE((OrenNayar{1.0, s2, true}.qualitativeAlbedo(c)), sup + 1e-6) << "sigma^2 " << s2 << " cos_i " << c;
  EXPECT_LE(sup, 1.03) << "the bound of EnergyAtMostOne";
}

TEST(OrenNayarReference, FullModelAlbedoStaysBelowTheBound) {
  double largest = 0.0, largestAwayFromGrazing = 0.0;
  for (double alpha : {0.05, 0.2, 0.3, 0.5, 1.0})
    for (float c : {0.9f, 0.5f, 0.3f, 0.2f, 0.1f}) {
      const auto b = roughDiffuse(alpha, 1.0, false);
      const double q = albedoByQuadrature(*b, c);
      EXPECT_NEAR(q, albedoByQuadrature(*b, c, kFineRule), kQuadratureTolerance) << "quadrature converged";
      EXPECT_LE(q, 1.03) << "alpha " << alpha << " cos_i " << c << " (EnergyAtMostOne's bound)";
      std::cout << "full model, rho 1, alpha " << alpha << " cos_i " << c << ": albedo " << q << "\n";
      largest = std::max(largest, q);
      if (c >= 0.2f) largestAwayFromGrazing = std::max(largestAwayFromGrazing, q);
    }
  std::cout << "full Oren-Nayar model, rho 1: largest albedo " << largest << ", " << largestAwayFromGrazing
            << " for cos_i >= 0.2\n";
}

}  // namespace
