// `sunsky`: daylight from the Hosek-Wilkie sky and the Preetham sun, baked at construction into
// a latitude-longitude map and sampled like `envmap` (Mitsuba 0.6's sunsky does the same).
#include "core/emitter/sunsky/hosek_wilkie.h"
#include "core/emitter/sunsky/latlong_emitter.h"
#include "core/emitter/sunsky/preetham_sun.h"
#include "core/emitter/sunsky/solar_position.h"
#include "core/plugin/builtin.h"
#include <cmath>
#include <sstream>

namespace lp {
namespace {

struct SunSkySettings {
  double turbidity = 3;
  Spectrum albedo{0.2f};
  SunPosition sun;  // in the emitter's local frame (+Y up)
  double stretch = 1;
  int resolution = 512;
  float skyScale = 1, sunScale = 1, sunRadiusScale = 1;
  bool extend = false;
  Transform toWorld;
};

// Local direction for a zenith angle and an azimuth, in the lat-long map's convention.
Vec3 localDirection(double zenith, double azimuth) {
  return Vec3(float(std::sin(azimuth) * std::sin(zenith)), float(std::cos(zenith)),
              float(-std::cos(azimuth) * std::sin(zenith)));
}

SunSkySettings readSettings(const Properties& props) {
  SunSkySettings s;
  s.turbidity = props.getFloat("turbidity", 3.f);
  if (!(s.turbidity >= 1.0 && s.turbidity <= 10.0)) props.fail("turbidity", "\"turbidity\" must lie in [1, 10]");
  s.albedo = props.getColor("albedo", Spectrum(0.2f));
  if (!(s.albedo.x >= 0 && s.albedo.y >= 0 && s.albedo.z >= 0 && maxComponent(s.albedo) <= 1.f))
    props.fail("albedo", "\"albedo\" must lie in [0, 1]");
  s.stretch = props.getFloat("stretch", 1.f);
  if (!(s.stretch >= 1.0 && s.stretch <= 2.0)) props.fail("stretch", "\"stretch\" must lie in [1, 2]");
  s.resolution = props.getInt32("resolution", 512);
  if (s.resolution < 8 || s.resolution > 16384 || s.resolution % 2 != 0)
    props.fail("resolution", "\"resolution\" must be an even number in [8, 16384]");
  const float scale = props.getFloat("scale", 1.f);
  s.skyScale = props.getFloat("skyScale", scale);
  s.sunScale = props.getFloat("sunScale", scale);
  s.sunRadiusScale = props.getFloat("sunRadiusScale", 1.f);
  if (!(s.skyScale >= 0.f)) props.fail("skyScale", "\"skyScale\" must not be negative");
  if (!(s.sunScale >= 0.f)) props.fail("sunScale", "\"sunScale\" must not be negative");
  if (s.sunRadiusScale == 0.f)
    props.fail("sunRadiusScale", "sunRadiusScale = 0 (a separate directional sun) is not supported; use a "
                                 "positive scale, or sunScale = 0 plus a <emitter type=\"directional\">");
  if (!(s.sunRadiusScale > 0.f && s.sunRadiusScale <= 100.f))
    props.fail("sunRadiusScale", "\"sunRadiusScale\" must lie in (0, 100]");
  s.extend = props.getBool("extend", false);
  s.toWorld = props.getTransform("toWorld", Transform());

  static const char* timeKeys[] = {"year", "month", "day", "hour", "minute", "second", "latitude", "longitude",
                                   "timezone"};
  if (props.has("sunDirection")) {
    for (const char* key : timeKeys)
      if (props.has(key))
        props.fail(key, std::string("\"") + key + "\" and \"sunDirection\" both place the sun; give only one");
    const Vec3 world = props.getVector("sunDirection");
    if (!(glm::length(world) > 0.f)) props.fail("sunDirection", "\"sunDirection\" must be a nonzero vector");
    const Vec3 local = glm::normalize(s.toWorld.inverse().vector(world));
    s.sun.zenith = std::acos(std::clamp(double(local.y), -1.0, 1.0));
    s.sun.azimuth = std::atan2(double(local.x), double(-local.z));
    if (s.sun.azimuth < 0) s.sun.azimuth += 2.0 * M_PI;
  } else {
    DateTimePlace w;
    w.year = props.getInt32("year", 2010);
    w.month = props.getInt32("month", 7);
    w.day = props.getInt32("day", 10);
    w.hour = props.getFloat("hour", 15.f);
    w.minute = props.getFloat("minute", 0.f);
    w.second = props.getFloat("second", 0.f);
    w.latitude = props.getFloat("latitude", 35.6894f);
    w.longitude = props.getFloat("longitude", 139.6917f);
    w.timezone = props.getFloat("timezone", 9.f);
    s.sun = computeSunPosition(w);
  }
  if (s.sun.zenith > 0.5 * M_PI)
    throw LoadError(props.location(), "the sun is below the horizon, which the sky model does not cover");
  return s;
}

// Mitsuba divides the model's RGB output by the integral of the CIE Y curve in its tables.
constexpr double kHosekRgbNormalisation = 106.856980;

Image bakeSky(const SunSkySettings& s) {
  const int w = s.resolution, h = s.resolution / 2;
  Image img(w, h, 3);
  const HosekWilkieSky sky(s.turbidity, s.albedo, 0.5 * M_PI - s.sun.zenith);
  const double cosSun = std::cos(s.sun.zenith), sinSun = std::sin(s.sun.zenith);
  for (int y = 0; y < h; ++y) {
    const double zenith = (y + 0.5) * M_PI / h;
    double theta = zenith / s.stretch;  // `stretch` pulls the sky down below the horizon
    const bool below = std::cos(theta) <= 0.0;
    if (below && !s.extend) continue;
    if (below) theta = 0.5 * M_PI - 1e-4;  // `extend`: repeat the horizon downwards
    // Fade the extension out towards the nadir (a smoothstep of 2 - 2 zenith / pi).
    double fade = 1.0;
    if (s.extend) {
      const double t = std::clamp(2.0 - 2.0 * zenith / M_PI, 0.0, 1.0);
      fade = t * t * (3.0 - 2.0 * t);
    }
    for (int x = 0; x < w; ++x) {
      const double azimuth = (x + 0.5) * 2.0 * M_PI / w;
      const double cosGamma =
          std::cos(theta) * cosSun + std::sin(theta) * sinSun * std::cos(azimuth - s.sun.azimuth);
      const double gamma = std::acos(std::clamp(cosGamma, -1.0, 1.0));
      const Spectrum L = glm::max(sky.radiance(theta, gamma) / float(kHosekRgbNormalisation), Spectrum(0.f));
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = float(L[c] * fade * s.skyScale);
    }
  }
  return img;
}

// Adds the solar disk, widened by sunRadiusScale with its power kept: stratified directions in
// the widened cone each deposit L_sun * (true solid angle) / N, divided by the solid angle of
// the texel they land in.
void addSun(Image& img, const SunSkySettings& s) {
  if (s.sunScale <= 0.f) return;
  const Spectrum Lsun = preethamSunRadiance(s.sun.zenith, s.turbidity) * s.sunScale;
  const double radius = SunAngularRadiusDegrees * M_PI / 180.0;
  const double trueSolidAngle = 2.0 * M_PI * (1.0 - std::cos(radius));
  const double cosWide = std::cos(std::min(radius * s.sunRadiusScale, 0.5 * M_PI));
  const Vec3 centre = localDirection(s.sun.zenith * s.stretch, s.sun.azimuth);
  Vec3 tangent, bitangent;
  coordinateSystem(centre, tangent, bitangent);
  const int w = img.width, h = img.height;
  const int side = 128;  // 16384 stratified samples
  const double perSample = trueSolidAngle / double(side * side);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const double u = (i + 0.5) / side, v = (j + 0.5) / side;
      const double cosT = 1.0 - u * (1.0 - cosWide), sinT = std::sqrt(std::max(0.0, 1.0 - cosT * cosT));
      const double phi = 2.0 * M_PI * v;
      const Vec3 d = float(sinT * std::cos(phi)) * tangent + float(sinT * std::sin(phi)) * bitangent + float(cosT) * centre;
      const Point2 uv = LatLongMap::directionToUv(glm::normalize(d));
      const int x = std::clamp(int(uv.x * w), 0, w - 1), y = std::clamp(int(uv.y * h), 0, h - 1);
      const double texelSolidAngle = (2.0 * M_PI / w) * (std::cos(M_PI * y / h) - std::cos(M_PI * (y + 1) / h));
      for (int c = 0; c < 3; ++c) img.at(x, y, c) += float(Lsun[c] * perSample / texelSolidAngle);
    }
}

LatLongMap bakeMap(const SunSkySettings& s) {
  Image img = bakeSky(s);
  addSun(img, s);
  return LatLongMap(std::move(img), s.toWorld, 1.f);
}

class SunSkyEmitter final : public LatLongEmitter {
 public:
  explicit SunSkyEmitter(const Properties& props) : SunSkyEmitter(props, readSettings(props)) {}

  std::string toString() const override {
    std::ostringstream os;
    os << "sunsky[sky=Hosek-Wilkie 2012 (RGB), sun=Preetham 1999, turbidity=" << s_.turbidity << ", albedo=("
       << s_.albedo.x << ", " << s_.albedo.y << ", " << s_.albedo.z << "), sun zenith=" << s_.sun.zenith * 180.0 / M_PI
       << " deg, azimuth=" << s_.sun.azimuth * 180.0 / M_PI << " deg, skyScale=" << s_.skyScale
       << ", sunScale=" << s_.sunScale << ", sunRadiusScale=" << s_.sunRadiusScale << ", stretch=" << s_.stretch
       << ", extend=" << (s_.extend ? "true" : "false") << ", " << map_.width() << "x" << map_.height() << "]";
    return os.str();
  }

 private:
  SunSkyEmitter(const Properties& props, const SunSkySettings& s)
      : LatLongEmitter(bakeMap(s), readSamplingWeight(props)), s_(s) {
    if (!(maxComponent(map_.integral()) > 0.f))
      throw LoadError(props.location(), "the sun and sky emit nothing (skyScale and sunScale are both 0?)");
  }

  SunSkySettings s_;
};

}  // namespace

LP_REGISTER_BUILTIN(Emitter, "sunsky", SunSkyEmitter,
                    "Sun and sky (Mitsuba 0.6): Hosek-Wilkie 2012 RGB sky plus the Preetham 1999 sun, baked into "
                    "a lat-long map (+Y up) and importance-sampled.\n"
                    "- turbidity (float, 3): aerosols, in [1, 10]\n"
                    "- albedo (spectrum, 0.2): ground albedo (Mitsuba's code default; its manual says 0.15)\n"
                    "- sunDirection (vector) or year, month, day (2010, 7, 10), hour, minute, second (15, 0, 0), "
                    "latitude, longitude, timezone (35.6894, 139.6917, 9): where the sun is\n"
                    "- stretch (float, 1): in [1, 2], extends the sky below the horizon\n"
                    "- resolution (integer, 512): the map is resolution x resolution/2\n"
                    "- scale (float, 1), skyScale and sunScale (float, scale): radiance factors\n"
                    "- sunRadiusScale (float, 1): widens the sun keeping its power (0 is not supported)\n"
                    "- extend (boolean, false): repeat the horizon below it, fading out\n"
                    "- toWorld (transform, identity): rotation of the sky\n"
                    "- samplingWeight (float, 1)");

}  // namespace lp
