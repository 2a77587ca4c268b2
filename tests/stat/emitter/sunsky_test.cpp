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
