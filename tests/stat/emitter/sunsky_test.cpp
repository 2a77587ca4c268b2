// sunsky: sampling, consistency, sun placement and power, sky model sanity, solar position.
#include "emitter_helpers.h"
#include "core/emitter/sunsky/hosek_wilkie.h"
#include "core/emitter/sunsky/preetham_sun.h"
#include "core/emitter/sunsky/solar_position.h"
#include "core/math/transform.h"

using namespace lp;
using namespace lptest;

namespace {

const Point3 kCenter(0, 1, 0);
constexpr float kRadius = 4.f;

Properties sunsky(const Vec3& sunDirection) {
  Properties p("sunsky");
  p.setVector("sunDirection", sunDirection);
  return p;
}

TEST(SunSky, ChiSquareAndConsistency) {
  // A coarse map and a widened sun keep the chi-square quadrature resolving the disk.
  Properties p = sunsky(glm::normalize(Vec3(0.6f, 0.5f, -0.3f)));
  p.setInt("resolution", 64);
  p.setFloat("sunRadiusScale", 10.f);
  p.setFloat("skyScale", 5.f);
  auto sky = makeEmitter("sunsky", p, kCenter, kRadius);
  expectChi2(directSampler(*sky, Point3(0.f)), emitterChi2Options(41, kSpotAndEnvironmentChi2Tests),
             "sunsky sampleDirect");
  expectChi2(raySampler(*sky, 7), emitterChi2Options(42, kSpotAndEnvironmentChi2Tests), "sunsky sampleRay");
  expectInfiniteDirectConsistent(*sky, kCenter, kRadius);
  expectInfiniteRaysConsistent(*sky, kCenter, kRadius);
  EXPECT_NE(sky->toString().find("Hosek-Wilkie"), std::string::npos);
}

TEST(SunSky, SunSitsAtSunDirectionAndKeepsItsPower) {
  const Vec3 sunDir = glm::normalize(Vec3(0.88698f, 0.288862f, 0.360313f));  // the dining room's sun
  auto withSun = [&](float radiusScale, float sunScale) {
    Properties p = sunsky(sunDir);
    p.setFloat("sunRadiusScale", radiusScale);
    p.setFloat("sunScale", sunScale);
    return makeEmitter("sunsky", p, kCenter, kRadius);
  };
  auto small = withSun(3.75f, 1.f), large = withSun(8.f, 1.f), skyOnly = withSun(3.75f, 0.f);
  // The sun is far brighter than the sky, and sits where it was put.
  const float atSun = luminance(small->evalEnvironment(sunDir));
  const float zenith = luminance(small->evalEnvironment(Vec3(0, 1, 0)));
  EXPECT_GT(atSun, 1000.f * zenith) << atSun << " vs " << zenith;
  PCG32 rng(9, 9);
  int nearSun = 0;
  for (int i = 0; i < 4000; ++i) {
    EmitterDirectSample ds;
    small->sampleDirect(Point3(0.f), Point2(rng.nextFloat(), rng.nextFloat()), ds);
    if (glm::dot(ds.d, sunDir) > std::cos(3.f * Pi / 180.f)) ++nearSun;
  }
  EXPECT_GT(nearSun, 3000);  // importance sampling finds the sun
  // Widening the disk keeps the sun's power: L_sun * (its true solid angle) * pi R^2.
  const Spectrum sunPowerSmall = small->power() - skyOnly->power();
  const Spectrum sunPowerLarge = large->power() - skyOnly->power();
  const double trueOmega = 2.0 * Pi * (1.0 - std::cos(SunAngularRadiusDegrees * Pi / 180.0));
  const Spectrum expected = preethamSunRadiance(std::acos(double(sunDir.y)), 3.0) * float(trueOmega) *
                            (Pi * kRadius * kRadius);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(sunPowerSmall[c], expected[c], 2e-3f * expected[c]) << c;
    EXPECT_NEAR(sunPowerLarge[c], expected[c], 2e-3f * expected[c]) << c;
  }
}

TEST(SunSky, NothingBelowTheHorizonUnlessExtended) {
  auto plain = makeEmitter("sunsky", sunsky(Vec3(0, 1, 1)), kCenter, kRadius);
  EXPECT_EQ(luminance(plain->evalEnvironment(Vec3(0, -1, 0))), 0.f);
  EXPECT_EQ(luminance(plain->evalEnvironment(glm::normalize(Vec3(1, -0.2f, 0)))), 0.f);
  Properties p = sunsky(Vec3(0, 1, 1));
  p.setBool("extend", true);
  auto extended = makeEmitter("sunsky", p, kCenter, kRadius);
  EXPECT_GT(luminance(extended->evalEnvironment(glm::normalize(Vec3(1, -0.2f, 0)))), 0.f);
}

TEST(SunSky, HosekWilkieSkyLooksLikeADaySky) {
  // A high sun, turbidity 3: the zenith is blue (B > G > R), the sky brightens towards the sun
  // and towards the horizon opposite the sun compared with 60 degrees from it (the dark band).
  const HosekWilkieSky sky(3.0, Spectrum(0.2f), 60.0 * Pi / 180.0);
  const Spectrum zenith = sky.radiance(0.0, 30.0 * Pi / 180.0);
  EXPECT_GT(zenith.z, zenith.y);
  EXPECT_GT(zenith.y, zenith.x);
  EXPECT_GT(zenith.x, 0.f);
  const Spectrum nearSun = sky.radiance(35.0 * Pi / 180.0, 5.0 * Pi / 180.0);
  EXPECT_GT(luminance(nearSun), 2.f * luminance(zenith));
  // Continuity in turbidity across an integer (the interpolation between tables).
  const Spectrum a = HosekWilkieSky(3.999, Spectrum(0.2f), 0.5).radiance(0.7, 0.9);
  const Spectrum b = HosekWilkieSky(4.001, Spectrum(0.2f), 0.5).radiance(0.7, 0.9);
  EXPECT_TRUE(relativelyClose(a, b, 2e-3f)) << str(a) << " vs " << str(b);
  // A brighter ground brightens the sky.
  EXPECT_GT(luminance(HosekWilkieSky(3.0, Spectrum(0.8f), 0.5).radiance(1.2, 1.0)),
            luminance(HosekWilkieSky(3.0, Spectrum(0.0f), 0.5).radiance(1.2, 1.0)));
}

TEST(SunSky, PreethamSunIsWhiteAtNoonAndReddensLow) {
  const Spectrum high = preethamSunRadiance(10.0 * Pi / 180.0, 3.0);
  const Spectrum low = preethamSunRadiance(85.0 * Pi / 180.0, 3.0);
  // Order of magnitude: the extraterrestrial spectrum is ~2.5e4 W/(m^2 sr nm); the atmosphere
  // keeps most of it at noon.
  EXPECT_GT(high.y, 1e4f);
  EXPECT_LT(high.y, 3e4f);
  EXPECT_LT(luminance(low), 0.5f * luminance(high));
  EXPECT_GT(low.x / low.z, high.x / high.z);
  // The colour matching fit peaks where the CIE curves do.
  EXPECT_NEAR(cieXYZMatching(555.0).y, 1.0, 0.03);
  EXPECT_NEAR(cieXYZMatching(600.0).x, 1.06, 0.03);
}

TEST(SunSky, SolarPositionFromDateAndPlace) {
  // Equinox noon at (0, 0): the sun is within a few degrees of the zenith (2010-03-20 12:00 UT;
  // the equation of time puts solar noon near 12:07).
  DateTimePlace equinox;
  equinox.year = 2010; equinox.month = 3; equinox.day = 20; equinox.hour = 12; equinox.minute = 7;
  equinox.latitude = 0; equinox.longitude = 0; equinox.timezone = 0;
  EXPECT_LT(computeSunPosition(equinox).zenith * 180.0 / Pi, 1.0);
  // The north pole at the June solstice: the elevation is the declination, 23.44 degrees.
  DateTimePlace solstice;
  solstice.year = 2010; solstice.month = 6; solstice.day = 21; solstice.hour = 11;
  solstice.latitude = 90; solstice.longitude = 0; solstice.timezone = 0;
  EXPECT_NEAR(90.0 - computeSunPosition(solstice).zenith * 180.0 / Pi, 23.44, 0.05);
  // Mitsuba's default (Tokyo, 2010-07-10 15:00 JST): an afternoon sun in the west.
  const SunPosition tokyo = computeSunPosition(DateTimePlace());
  EXPECT_GT(tokyo.zenith * 180.0 / Pi, 35.0);
  EXPECT_LT(tokyo.zenith * 180.0 / Pi, 55.0);
  EXPECT_GT(tokyo.azimuth * 180.0 / Pi, 240.0);
  EXPECT_LT(tokyo.azimuth * 180.0 / Pi, 290.0);
  auto byDate = makeEmitter("sunsky", Properties("sunsky"), kCenter, kRadius);
  EXPECT_GT(luminance(byDate->power()), 0.f);
  EXPECT_GT(luminance(byDate->evalEnvironment(Vec3(0, 1, 0))), 0.f);
}

// Hosek-Wilkie, pinned to the published dataset (ArHosekSkyModelData_RGB.h of the authors'
// reference implementation, version 1.4a): the blue channel's block "albedo 0, turbidity 4" of
// datasetRGB3 (six Bezier control points of the nine parameters A, B, C, D, E, F, G, I, H) and its
// row of datasetRGBRad3, quoted here, evaluated by this test's own reading of the paper's
// equation (9) and section 5. Shown to fail: swapping H and I in the plugin's unpacking.
const double kPublishedBlue[6][9] = {
    {-1.448662e+00, -5.799075e-01, -2.833268e+01, 2.858023e+01, -9.134061e-03, 4.404783e-01, -2.709026e-06, 3.029357e+00, 5.540071e-01},
    {-2.061772e+00, -1.145190e+00, 7.918478e+00, -7.212525e+00, -2.020760e-02, 2.962715e-01, 4.689670e-02, 8.517209e-01, 2.334587e-01},
    {-6.413755e-01, 1.780425e-01, -2.412919e+00, 1.064484e+00, -1.949986e-02, 6.769741e-01, -1.752760e-01, 7.262714e+00, 1.325869e+00},
    {-1.304871e+00, -3.975581e-01, 1.219002e+00, 7.285178e-01, -2.710105e-01, 7.779727e-01, 3.247139e-01, -8.818168e-01, 1.839517e-01},
    {-1.001104e+00, -1.994801e-01, 3.676742e-01, -1.409737e+00, 2.901555e-01, 2.506940e-01, 2.468899e-03, 3.398923e+00, 8.584645e-01},
    {-1.111552e+00, -2.487204e-01, 7.410842e-01, 1.703749e+00, -5.007855e+00, 1.057763e+00, 1.354511e-01, 2.088715e+00, 6.600013e-01}};
const double kPublishedBlueRadiance[6] = {9.073074e-01, 2.330536e+00, -5.577596e+00, 1.961615e+01, 1.688365e+01, 1.446955e+01};

// The quintic Bezier curve through six published control points at x = (elevation /
// (pi/2))^(1/3) (the paper's section 5), by de Casteljau's construction.
double deCasteljau(double p[6], double x) {
  for (int level = 5; level > 0; --level)
    for (int i = 0; i < level; ++i) p[i] = (1.0 - x) * p[i] + x * p[i + 1];
  return p[0];
}
double bezierX(double elevation) { return std::cbrt(elevation / (0.5 * Pi)); }

// The nine parameters of a published block at x.
void blockParameters(const double (*block)[9], double x, double q[9]) {
  for (int k = 0; k < 9; ++k) {
    double p[6];
    for (int i = 0; i < 6; ++i) p[i] = block[i][k];
    q[k] = deCasteljau(p, x);
  }
}

// Equation (9) for one parameter set (A, B, C, D, E, F, G, I, H).
double equation9(const double* q, double theta, double gamma) {
  const double A = q[0], B = q[1], C = q[2], D = q[3], E = q[4], F = q[5], G = q[6], I = q[7], H = q[8];
  const double cg = std::cos(gamma), ct = std::cos(theta);
  const double mie = (1.0 + cg * cg) / std::pow(1.0 + H * H - 2.0 * H * cg, 1.5);
  return (1.0 + A * std::exp(B / (ct + 0.01))) * (C + D * std::exp(E * gamma) + F * cg * cg + G * mie + I * std::sqrt(ct));
}

// Blue radiance of the published block at solar elevation `elevation`.
double publishedBlue(double elevation, double theta, double gamma) {
  const double x = bezierX(elevation);
  double q[9];
  blockParameters(kPublishedBlue, x, q);
  double r[6];
  for (int i = 0; i < 6; ++i) r[i] = kPublishedBlueRadiance[i];
  return deCasteljau(r, x) * equation9(q, theta, gamma);
}

TEST(SunSky, HosekWilkieMatchesThePublishedDataset) {
  for (double elevationDeg : {90.0, 11.25, 40.0, 2.0}) {
    const double elevation = elevationDeg * Pi / 180.0;
    const HosekWilkieSky sky(4.0, Spectrum(0.f), elevation);
    for (double thetaDeg : {0.0, 30.0, 60.0, 85.0})
      for (double gammaDeg : {3.0, 20.0, 60.0, 120.0, 170.0}) {
        const double theta = thetaDeg * Pi / 180.0, gamma = gammaDeg * Pi / 180.0;
        const double expected = publishedBlue(elevation, theta, gamma);
        EXPECT_NEAR(sky.radiance(theta, gamma).z, expected, 1e-5 * std::abs(expected))
            << "elevation " << elevationDeg << ", theta " << thetaDeg << ", gamma " << gammaDeg;
      }
  }
  // The reference implementation blends the parameters and the radiance scale linearly in
  // albedo, each on its own, so half albedo lies between the two skies but is not their mean.
  const double elevation = 0.6;
  const float dark = HosekWilkieSky(4.0, Spectrum(0.f), elevation).radiance(0.8, 0.9).z;
  const float bright = HosekWilkieSky(4.0, Spectrum(1.f), elevation).radiance(0.8, 0.9).z;
  const float half = HosekWilkieSky(4.0, Spectrum(0.5f), elevation).radiance(0.8, 0.9).z;
  EXPECT_GT(half, dark);
  EXPECT_LT(half, bright);
}

// Two more published pieces: the red channel's block "albedo 0, turbidity 3" of datasetRGB1
// (its shape, without the radiance scale: ratios of radiances), and the last control point of the
// blue block "albedo 0, turbidity 3" with its datasetRGBRad3 row (at solar elevation 90 degrees
// only the last control point counts), which with the turbidity-4 block above pins the blend
// between integer turbidities.
const double kPublishedRed3[6][9] = {
    {-1.135338e+00, -1.716160e-01, -1.499253e+00, 2.373491e+00, -1.654023e-01, 9.566404e-01, 1.113453e-01, 4.528473e+00, 6.579439e-01},
    {-1.132780e+00, -1.456214e-01, -1.736672e+00, 1.756589e+00, -1.087003e-01, 3.757927e-01, 2.525070e-01, 7.178513e+00, 5.003814e-01},
    {-1.167176e+00, -2.927225e-01, 5.727667e+00, -3.139244e+00, -6.425204e-01, 2.822634e+00, -1.457812e-01, -6.787080e+00, 1.017072e+00},
    {-1.042529e+00, 4.110823e-02, -4.000629e+00, 4.362364e+00, 1.090540e+00, -1.338674e+00, 8.246964e-01, 1.095249e+01, 2.912211e-01},
    {-1.061598e+00, -2.096143e-01, 3.803155e+00, -7.977069e+00, -3.637880e+00, 3.707671e+00, -1.903128e-01, -3.397953e+00, 9.971500e-01},
    {-1.073560e+00, -2.077964e-01, 1.492052e+00, 1.626322e+01, -5.015304e+00, -4.059889e-01, 2.659782e-01, 6.395380e-01, 5.634436e-01}};
const double kPublishedBlue3Last[9] = {-1.087130e+00, -2.038013e-01, 7.260801e-01, 9.164376e-01, -5.006183e+00,
                                       1.511271e+00,  1.257134e-01,  2.715439e+00, 6.201652e-01};
const double kPublishedBlue3LastRadiance = 1.400530e+01;

TEST(SunSky, HosekWilkieRedShapeAndTurbidityBlendMatchThePublishedDataset) {
  // Red, turbidity 3, elevation 25 degrees: every direction's radiance relative to the zenith's.
  // Shown to fail: H and I swapped in the plugin.
  const double elevation = 25.0 * Pi / 180.0;
  double q[9];
  blockParameters(kPublishedRed3, bezierX(elevation), q);
  const HosekWilkieSky red(3.0, Spectrum(0.f), elevation);
  const double zenithOurs = red.radiance(0.0, 65.0 * Pi / 180.0).x, zenithPublished = equation9(q, 0.0, 65.0 * Pi / 180.0);
  for (double thetaDeg : {20.0, 50.0, 80.0})
    for (double gammaDeg : {5.0, 40.0, 100.0, 160.0}) {
      const double theta = thetaDeg * Pi / 180.0, gamma = gammaDeg * Pi / 180.0;
      const double expected = equation9(q, theta, gamma) / zenithPublished;
      EXPECT_NEAR(red.radiance(theta, gamma).x / zenithOurs, expected, 1e-5 * expected) << thetaDeg << " " << gammaDeg;
    }
  // Turbidity 3.25 at elevation 90 degrees: parameters and scale 3/4 of the way from the
  // turbidity-4 block's last control point to the turbidity-3 one's. Shown to fail: the two
  // blend weights exchanged in the plugin.
  double mid[9];
  for (int k = 0; k < 9; ++k) mid[k] = 0.75 * kPublishedBlue3Last[k] + 0.25 * kPublishedBlue[5][k];
  const double scale = 0.75 * kPublishedBlue3LastRadiance + 0.25 * kPublishedBlueRadiance[5];
  const HosekWilkieSky blend(3.25, Spectrum(0.f), 0.5 * Pi);
  for (double thetaDeg : {0.0, 45.0, 80.0}) {
    const double theta = thetaDeg * Pi / 180.0, gamma = theta;  // the sun at the zenith: gamma = theta
    const double expected = scale * equation9(mid, theta, gamma);
    EXPECT_NEAR(blend.radiance(theta, gamma).z, expected, 1e-5 * expected) << thetaDeg;
  }
}

// Preetham's sun, pinned to appendix A.2 worked by hand: at 550 nm, zenith 0, turbidity 3:
// Kasten's air mass m = 0.999494, Rayleigh exp(-0.008735 * 0.55^-4.08 * m) = 0.904762, Angstrom
// beta = 0.0923907 and exp(-beta * 0.55^-1.3 * m) = 0.818010, ozone exp(-0.085 * 0.35 * m) =
// 0.970703, times Iqbal's extraterrestrial 25503.8 W / (m^2 sr nm): 18322.5. At 720 nm, zenith
// 60 degrees (m = 1.99276): 19427.2 * Rayleigh 0.935666 * aerosol 0.754125 * ozone (k = 0.014)
// 0.990283 * water vapour (k = 1, w = 2 cm) 0.876711 = 11901.2. At 450 nm, zenith 80 degrees,
// turbidity 6: 219.25. Shown to fail: a Rayleigh exponent of -4 instead of -4.08.
TEST(SunSky, PreethamSunMatchesAppendixA2ByHand) {
  EXPECT_NEAR(preethamSunSpectralRadiance(550.0, 0.0, 3.0), 18322.5, 0.5);
  EXPECT_NEAR(preethamSunSpectralRadiance(720.0, 60.0 * Pi / 180.0, 3.0), 11901.2, 0.5);
  EXPECT_NEAR(preethamSunSpectralRadiance(450.0, 80.0 * Pi / 180.0, 6.0), 219.25, 0.05);
  // The RGB value's luminance is the spectrum weighted by the CIE 1931 ybar of the published
  // 10 nm table (380..780 nm), not by the analytic fit the plugin uses: within 1%.
  const double ybar[41] = {0.000039, 0.00012, 0.000396, 0.00121, 0.004, 0.0116, 0.023, 0.038, 0.06, 0.09098, 0.13902,
                           0.20802,  0.323,   0.503,    0.71,    0.862, 0.954,  0.99495, 0.995, 0.952, 0.87, 0.757,
                           0.631,    0.503,   0.381,    0.265,   0.175, 0.107,  0.061, 0.032, 0.017, 0.00821, 0.004102,
                           0.002091, 0.001047, 0.00052, 0.000249, 0.00012, 0.00006, 0.00003, 0.000015};
  for (double thetaDeg : {10.0, 50.0, 80.0}) {
    double weighted = 0, norm = 0;
    for (int i = 0; i < 41; ++i) {
      weighted += ybar[i] * preethamSunSpectralRadiance(380.0 + 10.0 * i, thetaDeg * Pi / 180.0, 3.0);
      norm += ybar[i];
    }
    const double Y = weighted / norm;
    EXPECT_NEAR(luminance(preethamSunRadiance(thetaDeg * Pi / 180.0, 3.0)), Y, 0.01 * Y) << thetaDeg;
  }
}

// The solar position against the worked example of NREL's Solar Position Algorithm (I. Reda and
// A. Andreas, NREL/TP-560-34302, 2004/2008, table A5.1): Golden, Colorado, 2003-10-17 12:30:30
// local time (UTC-7), latitude 39.742476, longitude -105.1786: topocentric zenith 50.11162 and
// azimuth 194.34024 degrees. SPA's zenith includes atmospheric refraction for 820 mbar and 11 C
// (its equation 42: 0.01633 degrees at that elevation), which PSA leaves out, so the geometric
// zenith is 50.12795. PSA's stated accuracy is 0.5 arcminutes (0.0083 degrees): the bound is
// 0.01 degrees; ours is 50.1299 and 194.3390. Shown to fail: a sidereal time 12 s late (an
// hour angle 0.05 degrees off) gives 50.1395 and 194.4019. Not seen: the parallax term (0.0019
// degrees here) and the aberration constant (0.0065 degrees) are below the bound.
TEST(SunSky, SolarPositionMatchesTheSpaWorkedExample) {
  DateTimePlace golden;
  golden.year = 2003; golden.month = 10; golden.day = 17; golden.hour = 12; golden.minute = 30; golden.second = 30;
  golden.latitude = 39.742476; golden.longitude = -105.1786; golden.timezone = -7;
  const SunPosition p = computeSunPosition(golden);
  std::cout << "PSA at the SPA example: zenith " << p.zenith * 180.0 / Pi << ", azimuth " << p.azimuth * 180.0 / Pi
            << " degrees\n";
  EXPECT_NEAR(p.zenith * 180.0 / Pi, 50.11162 + 0.01633, 0.01);
  EXPECT_NEAR(p.azimuth * 180.0 / Pi, 194.34024, 0.01);
}

TEST(SunSky, BadParametersAreLoadErrors) {
  Properties both = sunsky(Vec3(0, 1, 0));
  both.setFloat("hour", 12.f);
  EXPECT_THROW(makeEmitter("sunsky", both), LoadError);
  Properties below = sunsky(Vec3(0, -1, 0.2f));
  EXPECT_THROW(makeEmitter("sunsky", below), LoadError);
  Properties turbid = sunsky(Vec3(0, 1, 0));
  turbid.setFloat("turbidity", 12.f);
  EXPECT_THROW(makeEmitter("sunsky", turbid), LoadError);
  Properties directional = sunsky(Vec3(0, 1, 0));
  directional.setFloat("sunRadiusScale", 0.f);
  EXPECT_THROW(makeEmitter("sunsky", directional), LoadError);
}

}  // namespace
