#include "core/bsdf/rough_transmittance.h"
#include "core/bsdf/fresnel.h"
#include <tbb/parallel_for.h>
#include <algorithm>
#include <cmath>

namespace lp {

namespace {

// Gauss-Legendre nodes and weights on [a, b]: roots of P_n by Newton's method from the
// Chebyshev-like initial guesses cos(pi (i + 3/4) / (n + 1/2)) (Abramowitz and Stegun 25.4.29;
// Press et al., Numerical Recipes, 3rd ed., sec. 4.6.1, for the recurrence).
void gaussLegendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = 0.0;  // P_j(z) by the three-term recurrence
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    const double weight = 2.0 / ((1.0 - z * z) * dp * dp);
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    x[i] = mid - half * z;
    x[n - 1 - i] = mid + half * z;
    w[i] = w[n - 1 - i] = half * weight;
  }
}

// One node of the quadrature over theta_m: cos(theta_m) from the isotropic D(m) cos(theta_m)
// inverse CDF u (the maps of MicrofacetDistribution::sampleAll, here in double precision), after
// a substitution u(s) that removes the 1 / cos(theta_m) growth of the visible-normal weight at
// grazing normals: u = 1 - (1 - s)^2 for Beckmann and GGX, whose grazing end is u -> 1, and
// u = s^2 for Phong, where u = cos^(e+2) puts it at u -> 0. Returns du/ds.
double thetaNode(MicrofacetType type, double alpha, double s, double& cosM) {
  switch (type) {
    case MicrofacetType::Beckmann: {
      const double oneMinusU = (1.0 - s) * (1.0 - s);
      cosM = 1.0 / std::sqrt(1.0 - alpha * alpha * std::log(oneMinusU));
      return 2.0 * (1.0 - s);
    }
    case MicrofacetType::GGX: {
      const double oneMinusU = (1.0 - s) * (1.0 - s);
      cosM = 1.0 / std::sqrt(1.0 + alpha * alpha * (1.0 - oneMinusU) / oneMinusU);
      return 2.0 * (1.0 - s);
    }
    case MicrofacetType::Phong: {
      const double e = std::max(2.0 / (alpha * alpha) - 2.0, 0.0);
      cosM = std::pow(s * s, 1.0 / (e + 2.0));
      return 2.0 * s;
    }
  }
  cosM = 1.0;
  return 1.0;
}

// Catmull-Rom spline through equally spaced values on [0, 1], with linearly extrapolated end points.
float catmullRom(const std::vector<float>& v, float x) {
  const int n = int(v.size());
  const float pos = std::clamp(x, 0.f, 1.f) * float(n - 1);
  const int i = std::min(int(pos), n - 2);
  const float f = pos - float(i);
  const float p1 = v[i], p2 = v[i + 1];
  const float p0 = i > 0 ? v[i - 1] : 2.f * p1 - p2;
  const float p3 = i + 2 < n ? v[i + 2] : 2.f * p2 - p1;
  return 0.5f * (2.f * p1 + (p2 - p0) * f + (2.f * p0 - 5.f * p1 + 4.f * p2 - p3) * f * f +
                 (3.f * (p1 - p2) + p3 - p0) * f * f * f);
}

}  // namespace

double roughTransmittance(const MicrofacetDistribution& distr, float eta, double cosThetaI, int resolution) {
  if (!(cosThetaI > 0.0)) return 0.0;
  cosThetaI = std::min(cosThetaI, 1.0);
  const Vec3 wi(float(std::sqrt(std::max(0.0, 1.0 - cosThetaI * cosThetaI))), 0.f, float(cosThetaI));
  const double g1i = 1.0 / (1.0 + distr.smithLambda(wi));
  std::vector<double> s, ws, phi, wphi;
  gaussLegendre(resolution, 0.0, 1.0, s, ws);
  gaussLegendre(resolution, 0.0, M_PI, phi, wphi);
  std::vector<double> cosPhi(resolution), sinPhi(resolution);
  for (int j = 0; j < resolution; ++j) {
    cosPhi[j] = std::cos(phi[j]);
    sinPhi[j] = std::sin(phi[j]);
  }
  double sum = 0.0;
  for (int k = 0; k < resolution; ++k) {
    double cosM;
    const double weightS = ws[k] * thetaNode(distr.type(), distr.alphaU(), s[k], cosM);
    if (!(cosM > 0.0)) continue;
    const double sinM = std::sqrt(std::max(0.0, 1.0 - cosM * cosM));
    double ring = 0.0;
    for (int j = 0; j < resolution; ++j) {
      const Vec3 m(float(sinM * cosPhi[j]), float(sinM * sinPhi[j]), float(cosM));
      const double c = glm::dot(wi, m);
      if (c <= 0.0) continue;  // a facet wi cannot see
      float cosT;
      const double F = fresnelDielectric(float(c), eta, cosT);
      if (F >= 1.0) continue;  // total internal reflection
      // Refraction about m (Snell): tangential part scaled by 1/eta, normal part -|cos theta_t|.
      const Vec3 wo = -wi / eta + m * float(c / eta - std::abs(cosT));
      const double g1o = distr.G1(wo, m);
      // E over visible normals: G1(wi,m) (wi.m) D(m) / cos_i dm = G1 (wi.m) / (cos_i cos_m) du dphi/2pi.
      ring += wphi[j] * (1.0 - F) * g1o * c / (cosThetaI * cosM);
    }
    sum += weightS * ring;
  }
  return g1i * sum * 2.0 / (2.0 * M_PI);  // phi over [0, pi] counts twice
}

double roughDiffuseTransmittance(const MicrofacetDistribution& distr, float eta, int resolution, int muNodes) {
  // The integrand has a (smoothed) kink at the critical angle sin(theta_c) = eta when eta < 1;
  // integrating the two sides separately keeps Gauss-Legendre accurate.
  const double muCrit = eta < 1.f ? std::sqrt(std::max(0.0, 1.0 - double(eta) * eta)) : 0.0;
  double total = 0.0;
  for (int piece = 0; piece < 2; ++piece) {
    const double a = piece == 0 ? 0.0 : muCrit, b = piece == 0 ? muCrit : 1.0;
    if (b - a <= 0.0) continue;
    std::vector<double> mu, w;
    gaussLegendre(muNodes, a, b, mu, w);
    for (int i = 0; i < muNodes; ++i) total += w[i] * 2.0 * mu[i] * roughTransmittance(distr, eta, mu[i], resolution);
  }
  return total;
}

RoughTransmittanceTable::RoughTransmittanceTable(MicrofacetType type, float eta, float alphaMin, float alphaMax,
                                                 bool withCurve)
    : type_(type), eta_(eta) {
  alphaMin = std::max(alphaMin, 1e-4f);  // MicrofacetDistribution's own lower limit
  alphaMax = std::max(alphaMax, alphaMin);
  const int count = alphaMax > alphaMin ? AlphaNodes : 1;
  for (int j = 0; j < count; ++j) {
    const float t = count > 1 ? float(j) / float(count - 1) : 0.f;
    const float alpha = alphaMin + (alphaMax - alphaMin) * t * t;
    const MicrofacetDistribution distr(type, alpha, alpha, false);
    alphas_.push_back(alpha);
    diffuse_.push_back(float(roughDiffuseTransmittance(distr, eta)));
    std::vector<float> curve;
    if (withCurve) {
      curve.resize(CosNodes);
      // Each node is an independent 2D quadrature: spread them over the available cores.
      tbb::parallel_for(0, CosNodes, [&](int k) {
        const double x = double(k) / (CosNodes - 1);
        curve[k] = float(roughTransmittance(distr, eta, x * x * x * x));
      });
    }
    curves_.push_back(std::move(curve));
  }
}

void RoughTransmittanceTable::bracket(float alpha, size_t& lower, float& weight) const {
  const size_t n = alphas_.size();
  if (n == 1) {
    lower = 0;
    weight = 0.f;
    return;
  }
  const float range = alphas_.back() - alphas_.front();
  const float t = std::sqrt(std::clamp((alpha - alphas_.front()) / range, 0.f, 1.f)) * float(n - 1);
  lower = std::min(size_t(t), n - 2);
  weight = t - float(lower);
}

float RoughTransmittanceTable::eval(float cosTheta, float alpha) const {
  if (curves_.front().empty() || !(cosTheta > 0.f)) return 0.f;
  const float x = std::sqrt(std::sqrt(std::min(cosTheta, 1.f)));
  size_t i;
  float w;
  bracket(alpha, i, w);
  float value = catmullRom(curves_[i], x);
  if (w > 0.f) value = (1.f - w) * value + w * catmullRom(curves_[i + 1], x);
  return clamp01(value);
}

float RoughTransmittanceTable::evalDiffuse(float alpha) const {
  size_t i;
  float w;
  bracket(alpha, i, w);
  return w > 0.f ? (1.f - w) * diffuse_[i] + w * diffuse_[i + 1] : diffuse_[i];
}

}  // namespace lp
