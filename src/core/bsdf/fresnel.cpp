#include "core/bsdf/fresnel.h"

namespace lp {

namespace {

// Unpolarised dielectric Fresnel reflectance (Hecht, Optics, 4th ed., sec. 4.6.2, eqs. 4.34 and
// 4.40, averaged over s and p), in double precision. cosI >= 0 on the incident side; etaRel =
// n_transmitted / n_incident. Returns 1 and cosT = 0 on total internal reflection.
double dielectricReflectance(double cosI, double etaRel, double& cosT) {
  const double sin2T = (1.0 - cosI * cosI) / (etaRel * etaRel);
  if (sin2T >= 1.0) {
    cosT = 0.0;
    return 1.0;
  }
  cosT = std::sqrt(1.0 - sin2T);
  const double rs = (cosI - etaRel * cosT) / (cosI + etaRel * cosT);
  const double rp = (etaRel * cosI - cosT) / (etaRel * cosI + cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// Composite Simpson rule of f over [a, b] with an even number of intervals.
template <typename F>
double simpson(F f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

}  // namespace

float fresnelDielectric(float cosThetaI, float eta, float& cosThetaT) {
  if (eta == 1.f) {  // index-matched: everything passes straight through
    cosThetaT = -cosThetaI;
    return 0.f;
  }
  const bool fromOutside = cosThetaI >= 0.f;
  const double etaRel = fromOutside ? eta : 1.0 / eta;
  double cosT;
  const double f = dielectricReflectance(std::min(1.0, std::abs(double(cosThetaI))), etaRel, cosT);
  cosThetaT = float(fromOutside ? -cosT : cosT);
  return float(f);
}

Spectrum fresnelConductor(float cosThetaI, const Spectrum& eta, const Spectrum& k) {
  // Exact reflectance of an absorbing medium with complex index n = eta + i k (Born and Wolf,
  // Principles of Optics, 7th ed., sec. 14.2, in the a/b parametrisation of Heavens, Optical
  // Properties of Thin Solid Films, 1955): with a^2 + b^2 = |n^2 - sin^2|,
  //   Rs = (a^2+b^2 - 2a cos + cos^2) / (a^2+b^2 + 2a cos + cos^2)
  //   Rp = Rs (a^2+b^2 cos^2 - 2a cos sin^2 + sin^4) / (... + 2a cos sin^2 + ...)
  const double c = std::min(1.0, std::abs(double(cosThetaI)));
  const double c2 = c * c, s2 = 1.0 - c2, s4 = s2 * s2;
  Spectrum out;
  for (int i = 0; i < 3; ++i) {
    const double n = eta[i], kk = k[i];
    const double t = n * n - kk * kk - s2;
    const double a2b2 = std::sqrt(t * t + 4.0 * n * n * kk * kk);
    const double a = std::sqrt(std::max(0.0, 0.5 * (a2b2 + t)));
    const double rs = (a2b2 - 2.0 * a * c + c2) / (a2b2 + 2.0 * a * c + c2);
    const double rp = rs * (a2b2 * c2 - 2.0 * a * c * s2 + s4) / (a2b2 * c2 + 2.0 * a * c * s2 + s4);
    out[i] = float(0.5 * (rs + rp));
  }
  return out;
}

float fresnelDiffuseReflectance(float eta) {
  if (eta == 1.f) return 0.f;
  // Fdr = int_0^1 F(mu) 2 mu dmu. For eta < 1, directions with mu below the critical cosine are
  // totally reflected and contribute exactly muCrit^2; the smooth rest is integrated numerically.
  double muCrit = 0.0;
  if (eta < 1.f) muCrit = std::sqrt(std::max(0.0, 1.0 - double(eta) * eta));
  auto integrand = [eta](double mu) {
    double cosT;
    return dielectricReflectance(mu, eta, cosT) * 2.0 * mu;
  };
  // The integrand has a square-root edge at muCrit; substituting mu = muCrit + (1-muCrit) x^2
  // smooths it, so Simpson converges fast.
  auto smooth = [&](double x) {
    const double mu = muCrit + (1.0 - muCrit) * x * x;
    return integrand(mu) * 2.0 * (1.0 - muCrit) * x;
  };
  return float(muCrit * muCrit + simpson(smooth, 0.0, 1.0, 2048));
}

}  // namespace lp
