// Colour conversions for the value tags: the sRGB transfer function, spectra given as
// wavelength:value pairs, and black bodies, all to linear sRGB (Rec. 709 primaries, D65).
#pragma once
#include "core/math/vec.h"
#include <utility>
#include <vector>

namespace lp::xml {

// sRGB-encoded [0,1] value to linear (IEC 61966-2-1, section 5.2).
double srgbToLinear(double encoded);

// CIE 1931 2-degree colour matching functions, multi-lobe piecewise-Gaussian fit of
// Wyman, Sloan and Shirley, "Simple Analytic Approximations to the CIE XYZ Color Matching
// Functions", JCGT 2(2), 2013, equation 2. Wavelength in nanometres.
Vec3d cieXyzMatching(double wavelengthNm);

// A piecewise-linear spectrum through (wavelength nm, value) pairs sorted by wavelength, held
// constant beyond its first and last pair, converted to linear sRGB. Normalised so that a
// constant spectrum v becomes exactly (v, v, v).
Spectrum spectrumToLinearRgb(const std::vector<std::pair<double, double>>& samples);

// Planck's law: black-body spectral radiance in W / (m^2 sr nm) at `wavelengthNm`.
double planckRadiance(double wavelengthNm, double temperatureKelvin);
// A black body's spectral radiance converted as spectrumToLinearRgb does, times `scale`.
Spectrum blackbodyToLinearRgb(double temperatureKelvin, double scale);

}  // namespace lp::xml
