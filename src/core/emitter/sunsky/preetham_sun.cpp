#include "core/emitter/sunsky/preetham_sun.h"
#include <algorithm>
#include <cmath>

namespace lp {
namespace {

struct Table {
  const double* wavelengths;
  const double* values;
  int size;
  // Piecewise linear between the samples, zero outside them.
  double operator()(double lambda) const {
    if (lambda < wavelengths[0] || lambda > wavelengths[size - 1]) return 0.0;
    int i = int(std::upper_bound(wavelengths, wavelengths + size, lambda) - wavelengths) - 1;
    i = std::clamp(i, 0, size - 2);
    const double t = (lambda - wavelengths[i]) / (wavelengths[i + 1] - wavelengths[i]);
    return (1.0 - t) * values[i] + t * values[i + 1];
  }
};

// Ozone absorption coefficient k_o (1/cm), Preetham et al. 1999 table 3 (from Iqbal p. 127).
const double kOzoneWavelengths[] = {300, 305, 310, 315, 320, 325, 330, 335, 340, 345, 350, 355, 445, 450, 455, 460,
                                    465, 470, 475, 480, 485, 490, 495, 500, 505, 510, 515, 520, 525, 530, 535, 540,
                                    545, 550, 555, 560, 565, 570, 575, 580, 585, 590, 595, 600, 605, 610, 620, 630,
                                    640, 650, 660, 670, 680, 690, 700, 710, 720, 730, 740, 750, 760, 770, 780, 790};
const double kOzone[] = {10.0,  4.8,   2.7,   1.35,  0.8,   0.380, 0.160, 0.075, 0.04,  0.019, 0.007, 0.0,   0.003,
                         0.003, 0.004, 0.006, 0.008, 0.009, 0.012, 0.014, 0.017, 0.021, 0.025, 0.03,  0.035, 0.04,
                         0.045, 0.048, 0.057, 0.063, 0.07,  0.075, 0.08,  0.085, 0.095, 0.103, 0.110, 0.12,  0.122,
                         0.12,  0.118, 0.115, 0.12,  0.125, 0.130, 0.12,  0.105, 0.09,  0.079, 0.067, 0.057, 0.048,
                         0.036, 0.028, 0.023, 0.018, 0.014, 0.011, 0.010, 0.009, 0.007, 0.004, 0.0,   0.0};
// Uniformly mixed gases absorption coefficient k_g (Iqbal p. 130).
const double kGasWavelengths[] = {759, 760, 770, 771};
const double kGas[] = {0.0, 3.0, 0.210, 0.0};
// Water vapour absorption coefficient k_wa (Iqbal p. 130).
const double kWaterWavelengths[] = {689, 690, 700, 710, 720, 730, 740, 750, 760, 770, 780, 790, 800};
const double kWater[] = {0.0,   0.160e-1, 0.240e-1, 0.125e-1, 0.100e+1, 0.870,   0.610e-1,
                         0.100e-2, 0.100e-4, 0.100e-4, 0.600e-3, 0.175e-1, 0.360e-1};
// Extraterrestrial solar spectral radiance, W / (m^2 nm sr), 380..750 nm every 10 nm.
const double kSolarWavelengths[] = {380, 390, 400, 410, 420, 430, 440, 450, 460, 470, 480, 490, 500,
                                    510, 520, 530, 540, 550, 560, 570, 580, 590, 600, 610, 620, 630,
                                    640, 650, 660, 670, 680, 690, 700, 710, 720, 730, 740, 750};
const double kSolar[] = {16559.0, 16233.7, 21127.5, 25888.2, 25829.1, 24232.3, 26760.5, 29658.3,
                         30545.4, 30057.5, 30663.7, 28830.4, 28712.1, 27825.0, 27100.6, 27233.6,
                         26361.3, 25503.8, 25060.2, 25311.6, 25355.9, 25134.2, 24631.5, 24173.2,
                         23685.3, 23212.1, 22827.7, 22339.8, 21970.2, 21526.7, 21097.9, 20728.3,
                         20240.4, 19870.8, 19427.2, 19072.4, 18628.9, 18259.2};

const Table kOzoneTable{kOzoneWavelengths, kOzone, 64};
const Table kGasTable{kGasWavelengths, kGas, 4};
const Table kWaterTable{kWaterWavelengths, kWater, 13};
const Table kSolarTable{kSolarWavelengths, kSolar, 38};

double piecewiseGaussian(double x, double mu, double sigmaLow, double sigmaHigh) {
  const double t = (x - mu) / (x < mu ? sigmaLow : sigmaHigh);
  return std::exp(-0.5 * t * t);
}

}  // namespace

Vec3d cieXYZMatching(double l) {
  const double x = 1.056 * piecewiseGaussian(l, 599.8, 37.9, 31.0) + 0.362 * piecewiseGaussian(l, 442.0, 16.0, 26.7) -
                   0.065 * piecewiseGaussian(l, 501.1, 20.4, 26.2);
  const double y = 0.821 * piecewiseGaussian(l, 568.8, 46.9, 40.5) + 0.286 * piecewiseGaussian(l, 530.9, 16.3, 31.1);
  const double z = 1.217 * piecewiseGaussian(l, 437.0, 11.8, 36.0) + 0.681 * piecewiseGaussian(l, 459.0, 26.0, 13.8);
  return {x, y, z};
}

Spectrum xyzToLinearSRGB(const Vec3d& c) {
  return Spectrum(float(3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z),
                  float(-0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z),
                  float(0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z));
}

double preethamSunSpectralRadiance(double lambda, double theta, double turbidity) {
  // Appendix A.2: Angstrom's turbidity coefficient beta from the turbidity T, and the relative
  // optical mass m of Kasten's formula for the zenith angle theta (in degrees inside).
  const double beta = 0.04608365822050 * turbidity - 0.04586025928522;
  const double thetaDeg = theta * 180.0 / M_PI;
  const double m = 1.0 / (std::cos(theta) + 0.15 * std::pow(93.885 - thetaDeg, -1.253));
  const double alpha = 1.3, ozoneCm = 0.35, waterCm = 2.0;
  const double micron = lambda / 1000.0;
  const double tauR = std::exp(-m * 0.008735 * std::pow(micron, -4.08));  // Rayleigh
  const double tauA = std::exp(-m * beta * std::pow(micron, -alpha));     // aerosols
  const double tauO = std::exp(-m * kOzoneTable(lambda) * ozoneCm);       // ozone
  const double kg = kGasTable(lambda), kwa = kWaterTable(lambda);
  const double tauG = std::exp(-1.41 * kg * m / std::pow(1.0 + 118.93 * kg * m, 0.45));  // mixed gases
  const double tauWA = std::exp(-0.2385 * kwa * waterCm * m / std::pow(1.0 + 20.07 * kwa * waterCm * m, 0.45));
  return kSolarTable(lambda) * tauR * tauA * tauO * tauG * tauWA;
}

Spectrum preethamSunRadiance(double theta, double turbidity) {
  // The attenuated spectrum on 350..800 nm every 5 nm, linear in between (zero outside), then
  // X, Y, Z = integral of L * matching function / integral of ybar over 360..830 nm.
  double samples[91];
  for (int i = 0; i < 91; ++i) samples[i] = preethamSunSpectralRadiance(350.0 + 5.0 * i, theta, turbidity);
  Vec3d xyz(0.0);
  double yIntegral = 0.0;
  for (int l = 360; l <= 830; ++l) {
    double value = 0.0;
    if (l >= 350 && l <= 800) {
      const int i = std::min((l - 350) / 5, 89);
      const double t = (l - 350 - 5 * i) / 5.0;
      value = (1.0 - t) * samples[i] + t * samples[i + 1];
    }
    const Vec3d cmf = cieXYZMatching(double(l));
    xyz += value * cmf;
    yIntegral += cmf.y;
  }
  const Spectrum rgb = xyzToLinearSRGB(xyz / yIntegral);
  return glm::max(rgb, Spectrum(0.f));
}

}  // namespace lp
