// Radiance of the solar disk after atmospheric attenuation: A. J. Preetham, P. Shirley and
// B. Smits, "A Practical Analytic Model for Daylight", SIGGRAPH 1999, appendix A.2, with the
// extraterrestrial solar spectrum and absorption coefficients they take from M. Iqbal,
// "An Introduction to Solar Radiation" (1983). Converted to linear sRGB through the CIE 1931
// colour matching functions.
#pragma once
#include "core/math/vec.h"

namespace lp {

// Angular radius of the sun seen from the earth: half of an apparent diameter of 0.5358
// degrees (an average; it varies from about 0.526 to 0.545 over the year).
constexpr double SunAngularRadiusDegrees = 0.5358 * 0.5;

// Linear sRGB radiance (W / (m^2 sr nm), averaged against the CIE Y curve) of the sun seen at
// zenith angle `theta` (radians) through an atmosphere of the given turbidity.
Spectrum preethamSunRadiance(double theta, double turbidity);

// The same sun's spectral radiance at one wavelength (nm), W / (m^2 sr nm): the
// extraterrestrial spectrum times the transmittances of appendix A.2.
double preethamSunSpectralRadiance(double lambdaNm, double theta, double turbidity);

// CIE 1931 2-degree colour matching functions, by the multi-lobe piecewise-Gaussian fit of
// C. Wyman, P.-P. Sloan and P. Shirley, "Simple Analytic Approximations to the CIE XYZ Color
// Matching Functions", JCGT 2(2), 2013, equation 2.
Vec3d cieXYZMatching(double lambdaNm);

// XYZ to linear sRGB (IEC 61966-2-1, D65 white).
Spectrum xyzToLinearSRGB(const Vec3d& xyz);

}  // namespace lp
