#include "core/emitter/sunsky/hosek_wilkie.h"
#include <algorithm>
#include <cmath>

namespace lp {
namespace {

#include "core/emitter/sunsky/hosek_wilkie_rgb_data.inc"
#include "core/emitter/sunsky/hosek_wilkie_rgb_rad.inc"

// The dataset stores, per albedo and turbidity, six control points of a quintic Bezier curve
// in x = (solar elevation / (pi/2))^(1/3) (Hosek and Wilkie 2012, section 5): evaluates it.
double bezier5(const double* controlPoints, int stride, double x) {
  const double y = 1.0 - x;
  const double w[6] = {y * y * y * y * y,         5.0 * y * y * y * y * x, 10.0 * y * y * y * x * x,
                       10.0 * y * y * x * x * x, 5.0 * y * x * x * x * x, x * x * x * x * x};
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) sum += w[i] * controlPoints[i * stride];
  return sum;
}

}  // namespace

HosekWilkieSky::HosekWilkieSky(double turbidity, const Spectrum& albedo, double solarElevation) {
  turbidity = std::clamp(turbidity, 1.0, 10.0);
  const double x = std::cbrt(std::clamp(solarElevation / (0.5 * M_PI), 0.0, 1.0));
  // Linear interpolation between the two neighbouring integer turbidities and between albedo
  // 0 and 1 (section 5 of the paper).
  const int lower = std::min(int(turbidity), 10);
  const double t = turbidity - double(lower);
  for (int c = 0; c < 3; ++c) {
    const double a = std::clamp(double(albedo[c]), 0.0, 1.0);
    for (int k = 0; k < 9; ++k) params_[c][k] = 0.0;
    scale_[c] = 0.0;
    for (int albedoIndex = 0; albedoIndex < 2; ++albedoIndex) {
      const double wa = albedoIndex == 0 ? 1.0 - a : a;
      for (int step = 0; step < 2; ++step) {
        const int turb = lower + step;  // 1-based
        const double wt = step == 0 ? 1.0 - t : t;
        if (turb > 10 || wt == 0.0) continue;
        const int block = albedoIndex * 10 + (turb - 1);
        const double* coeffs = &kHosekRGBCoefficients[c][block * 54];
        for (int k = 0; k < 9; ++k) params_[c][k] += wa * wt * bezier5(coeffs + k, 9, x);
        scale_[c] += wa * wt * bezier5(&kHosekRGBRadiance[c][block * 6], 1, x);
      }
    }
  }
}

Spectrum HosekWilkieSky::radiance(double theta, double gamma) const {
  // Equation (9) of the paper: F(theta, gamma) = (1 + A exp(B / (cos theta + 0.01)))
  //   * (C + D exp(E gamma) + F cos^2 gamma + G chi(H, gamma) + I sqrt(cos theta)),
  // chi(g, a) = (1 + cos^2 a) / (1 + g^2 - 2 g cos a)^(3/2).
  const double cosTheta = std::max(0.0, std::cos(theta));
  const double cosGamma = std::cos(gamma);
  Spectrum out(0.f);
  for (int c = 0; c < 3; ++c) {
    const double* p = params_[c];
    const double A = p[0], B = p[1], C = p[2], D = p[3], E = p[4], F = p[5], G = p[6], I = p[7], H = p[8];
    const double chi = (1.0 + cosGamma * cosGamma) / std::pow(1.0 + H * H - 2.0 * H * cosGamma, 1.5);
    const double value = (1.0 + A * std::exp(B / (cosTheta + 0.01))) *
                         (C + D * std::exp(E * gamma) + F * cosGamma * cosGamma + G * chi + I * std::sqrt(cosTheta));
    out[c] = float(value * scale_[c]);
  }
  return out;
}

}  // namespace lp
