// Where the sun stands for a date, time and place: the PSA algorithm of M. Blanco-Muriel,
// D. C. Alarcon-Padilla, T. Lopez-Moratalla and M. Lara-Coira, "Computing the solar vector",
// Solar Energy 70(5), 431-441, 2001.
#pragma once

namespace lp {

struct DateTimePlace {
  int year = 2010, month = 7, day = 10;
  double hour = 15, minute = 0, second = 0;  // local time
  double latitude = 35.6894, longitude = 139.6917, timezone = 9;  // degrees, degrees east, hours
};

struct SunPosition {
  double zenith = 0;   // radians from the vertical
  double azimuth = 0;  // radians in [0, 2 pi), from north towards east
};

SunPosition computeSunPosition(const DateTimePlace& when);

}  // namespace lp
