// The RGB version of the Hosek-Wilkie sky model: L. Hosek and A. Wilkie, "An Analytic Model for
// Full Spectral Sky-Dome Radiance", ACM TOG 31(4), 2012 (SIGGRAPH). Coefficient data: see
// hosek_wilkie_rgb_data.inc.
#pragma once
#include "core/math/vec.h"

namespace lp {

class HosekWilkieSky {
 public:
  // turbidity in [1, 10], per-channel ground albedo in [0, 1], solar elevation above the
  // horizon in [0, pi/2] (radians).
  HosekWilkieSky(double turbidity, const Spectrum& albedo, double solarElevation);

  // Radiance for a view direction at zenith angle theta (< pi/2) and angle gamma to the sun, in
  // the dataset's RGB units (before any scaling).
  Spectrum radiance(double theta, double gamma) const;

 private:
  double params_[3][9];  // per channel: A, B, C, D, E, F, G, I, H (the dataset's order)
  double scale_[3];      // per channel radiance scale
};

}  // namespace lp
