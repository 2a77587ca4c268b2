#include "core/xml/color.h"
#include <cmath>

namespace lp::xml {

namespace {
// The visible range used for the XYZ integrals, in 1 nm steps (CIE 1931 tables span 360-830).
constexpr int MinWavelength = 360, MaxWavelength = 830;

// Wyman et al. 2013, equation 1: a Gaussian with different widths left and right of its mean.
double piecewiseGaussian(double x, double mean, double sigmaLeft, double sigmaRight) {
  const double t = (x - mean) / (x < mean ? sigmaLeft : sigmaRight);
  return std::exp(-0.5 * t * t);
}

// CIE XYZ to linear sRGB (IEC 61966-2-1, D65 white point).
Vec3d xyzToLinearSrgb(const Vec3d& c) {
  return Vec3d(3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z,
               -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
               0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z);
}

template <typename SpectralFunction>
Vec3d integrateXyz(SpectralFunction&& f) {
  Vec3d xyz(0.0);
  for (int w = MinWavelength; w <= MaxWavelength; ++w) xyz += f(double(w)) * cieXyzMatching(double(w));
  return xyz;
}

// Linear sRGB of the equal-energy spectrum, by which every result is divided per channel so that
// constant spectra come out grey (a white balance from illuminant E to the sRGB white).
const Vec3d& equalEnergyRgb() {
  static const Vec3d rgb = xyzToLinearSrgb(integrateXyz([](double) { return 1.0; }));
  return rgb;
}

Spectrum normalisedRgb(const Vec3d& xyz) {
  const Vec3d rgb = xyzToLinearSrgb(xyz) / equalEnergyRgb();
  return Spectrum(float(rgb.x), float(rgb.y), float(rgb.z));
}
}  // namespace

double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

Vec3d cieXyzMatching(double w) {
  const double x = 1.056 * piecewiseGaussian(w, 599.8, 37.9, 31.0) + 0.362 * piecewiseGaussian(w, 442.0, 16.0, 26.7) -
                   0.065 * piecewiseGaussian(w, 501.1, 20.4, 26.2);
  const double y = 0.821 * piecewiseGaussian(w, 568.8, 46.9, 40.5) + 0.286 * piecewiseGaussian(w, 530.9, 16.3, 31.1);
  const double z = 1.217 * piecewiseGaussian(w, 437.0, 11.8, 36.0) + 0.681 * piecewiseGaussian(w, 459.0, 26.0, 13.8);
  return Vec3d(x, y, z);
}

Spectrum spectrumToLinearRgb(const std::vector<std::pair<double, double>>& s) {
  if (s.empty()) return Spectrum(0.f);
  auto valueAt = [&s](double w) {
    if (w <= s.front().first) return s.front().second;
    if (w >= s.back().first) return s.back().second;
    size_t i = 1;
    while (s[i].first < w) ++i;
    const double t = (w - s[i - 1].first) / (s[i].first - s[i - 1].first);
    return (1 - t) * s[i - 1].second + t * s[i].second;
  };
  return normalisedRgb(integrateXyz(valueAt));
}

double planckRadiance(double wavelengthNm, double temperature) {
  // B(l, T) = 2 h c^2 / l^5 / (exp(h c / (l k T)) - 1), CODATA 2018 constants, l in metres.
  constexpr double h = 6.62607015e-34, c = 299792458.0, k = 1.380649e-23;
  const double l = wavelengthNm * 1e-9;
  const double perMetre = 2 * h * c * c / std::pow(l, 5) / std::expm1(h * c / (l * k * temperature));
  return perMetre * 1e-9;  // per metre of wavelength -> per nanometre
}

Spectrum blackbodyToLinearRgb(double temperature, double scale) {
  return normalisedRgb(integrateXyz([&](double w) { return planckRadiance(w, temperature); })) * float(scale);
}

}  // namespace lp::xml
