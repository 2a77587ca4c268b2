#include "core/emitter/sunsky/solar_position.h"
#include <cmath>

namespace lp {

SunPosition computeSunPosition(const DateTimePlace& w) {
  const double twoPi = 2.0 * M_PI, degToRad = M_PI / 180.0;
  // Universal time in decimal hours and the days since JD 2451545.0 (noon, 1 January 2000 UT),
  // with the integer-arithmetic Julian day of section 3.1.
  const double hoursUT = w.hour - w.timezone + (w.minute + w.second / 60.0) / 60.0;
  const int a = (w.month - 14) / 12;
  const int julianDayNumber = (1461 * (w.year + 4800 + a)) / 4 + (367 * (w.month - 2 - 12 * a)) / 12 -
                              (3 * ((w.year + 4900 + a) / 100)) / 4 + w.day - 32075;
  const double n = double(julianDayNumber) - 0.5 + hoursUT / 24.0 - 2451545.0;

  // Ecliptic coordinates (section 3.2).
  const double omega = 2.1429 - 0.0010394594 * n;
  const double meanLongitude = 4.8950630 + 0.017202791698 * n;
  const double meanAnomaly = 6.2400600 + 0.0172019699 * n;
  const double eclipticLongitude = meanLongitude + 0.03341607 * std::sin(meanAnomaly) +
                                   0.00034894 * std::sin(2.0 * meanAnomaly) - 0.0001134 - 0.0000203 * std::sin(omega);
  const double obliquity = 0.4090928 - 6.2140e-9 * n + 0.0000396 * std::cos(omega);

  // Celestial coordinates (section 3.3).
  const double sinLongitude = std::sin(eclipticLongitude);
  double rightAscension = std::atan2(std::cos(obliquity) * sinLongitude, std::cos(eclipticLongitude));
  if (rightAscension < 0.0) rightAscension += twoPi;
  const double declination = std::asin(std::sin(obliquity) * sinLongitude);

  // Local coordinates (section 3.4), with the parallax correction of the zenith angle.
  const double gmst = 6.6974243242 + 0.0657098283 * n + hoursUT;
  const double lmst = (gmst * 15.0 + w.longitude) * degToRad;
  const double latitude = w.latitude * degToRad;
  const double hourAngle = lmst - rightAscension;
  SunPosition p;
  p.zenith = std::acos(std::cos(latitude) * std::cos(hourAngle) * std::cos(declination) +
                       std::sin(declination) * std::sin(latitude));
  p.azimuth = std::atan2(-std::sin(hourAngle),
                         std::tan(declination) * std::cos(latitude) - std::sin(latitude) * std::cos(hourAngle));
  if (p.azimuth < 0.0) p.azimuth += twoPi;
  const double earthMeanRadiusKm = 6371.01, astronomicalUnitKm = 149597890.0;
  p.zenith += (earthMeanRadiusKm / astronomicalUnitKm) * std::sin(p.zenith);
  return p;
}

}  // namespace lp
