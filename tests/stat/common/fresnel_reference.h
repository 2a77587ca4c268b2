// Fresnel reflectances written independently of core/bsdf/fresnel.cpp, in double precision, for
// the tests to pin the renderer's Fresnel terms to. Two forms, from the textbooks rather than from
// the code's parametrisations:
//  - a real interface through the Snell angles: Hecht, Optics, 4th ed., sec. 4.6.2, eqs. 4.42 and
//    4.43 (Rs = sin^2(ti - tt) / sin^2(ti + tt), Rp = tan^2(ti - tt) / tan^2(ti + tt));
//  - any interface (absorbing or not, also beyond the critical angle) through the complex
//    amplitude coefficients: Born and Wolf, Principles of Optics, 7th ed., sec. 1.5.2, eq. 21, with
//    the complex index n (sec. 14.2) and n cos(tt) = sqrt(n^2 - sin^2 ti) on the branch with a
//    non-negative imaginary part (the transmitted wave decays away from the interface):
//      rs = (cos ti - n cos tt) / (cos ti + n cos tt),  rp = (n^2 cos ti - n cos tt) / (n^2 cos ti + n cos tt).
// n is always the index of the far side over the index of the incident side.
#pragma once
#include <cmath>
#include <complex>

namespace lptest::fresnelref {

struct Reflectance {
  double s = 0.0, p = 0.0;
  double unpolarised() const { return 0.5 * (s + p); }
};

// Real n, 0 < thetaI < pi/2 (radians), no total internal reflection (sin thetaI < n).
inline Reflectance bySnellAngles(double thetaI, double n) {
  const double thetaT = std::asin(std::sin(thetaI) / n);
  const double rs = std::sin(thetaI - thetaT) / std::sin(thetaI + thetaT);
  const double rp = std::tan(thetaI - thetaT) / std::tan(thetaI + thetaT);
  return {rs * rs, rp * rp};
}

// Any complex n = eta + i k with k >= 0; cosI in [0, 1].
inline Reflectance byAmplitudes(double cosI, std::complex<double> n) {
  const double sin2 = 1.0 - cosI * cosI;
  std::complex<double> nCosT = std::sqrt(n * n - sin2);
  if (nCosT.imag() < 0.0) nCosT = -nCosT;
  const std::complex<double> rs = (cosI - nCosT) / (cosI + nCosT);
  const std::complex<double> rp = (n * n * cosI - nCosT) / (n * n * cosI + nCosT);
  return {std::norm(rs), std::norm(rp)};
}

}  // namespace lptest::fresnelref
