#include "core/bsdf/microfacet.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

namespace lp {

namespace {

constexpr double SqrtPi = 1.77245385090551602730;

// Inverse error function: Winitzki's closed-form approximation ("A handy approximation for the
// error function and its inverse", 2008; relative error ~2e-3) as the start, then Newton steps on
// erf(y) = z, which converge quadratically (three steps reach double precision).
double inverseErf(double z) {
  z = std::clamp(z, -1.0 + 1e-15, 1.0 - 1e-15);
  const double a = 0.147;
  const double ln = std::log((1.0 - z) * (1.0 + z));
  const double t = 2.0 / (Pi * a) + 0.5 * ln;
  double y = std::copysign(std::sqrt(std::sqrt(t * t - ln / a) - t), z);
  for (int i = 0; i < 3; ++i) y -= (std::erf(y) - z) / (2.0 / SqrtPi * std::exp(-y * y));
  return y;
}

// x-slope of the visible Beckmann slopes for alpha = 1 [HD14 sec. 4 and its supplement]: with
// wi at angle theta in the xz-plane, the visible slopes have density proportional to
// max(0, cot(theta) - x) exp(-x^2 - y^2), so x has the (unnormalised) CDF
//   C(x) = cot (1 + erf x) / 2 + exp(-x^2) / (2 sqrt(pi)),   x <= cot,
// whose total C(cot) equals cot (1 + Lambda) [W07 eq. 25]. We invert it with Newton's method
// kept inside a shrinking bracket (so it cannot diverge), in double precision.
double sampleBeckmannVisibleSlopeX(double cotTheta, double u) {
  auto cdf = [cotTheta](double x) { return 0.5 * cotTheta * std::erfc(-x) + std::exp(-x * x) / (2.0 * SqrtPi); };
  double lo = -7.0, hi = std::min(cotTheta, 7.0);  // the mass beyond |x| = 7 is below 1e-21
  const double target = u * cdf(cotTheta);
  double x = std::clamp(0.0, lo, hi);
  for (int it = 0; it < 60; ++it) {
    const double f = cdf(x) - target;
    if (std::abs(f) <= 1e-14 * target || hi - lo < 1e-13) break;
    if (f > 0.0) hi = x; else lo = x;
    const double density = (cotTheta - x) * std::exp(-x * x) / SqrtPi;
    double next = density > 0.0 ? x - f / density : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
  }
  return x;
}

}  // namespace

const char* microfacetTypeName(MicrofacetType type) {
  switch (type) {
    case MicrofacetType::Beckmann: return "beckmann";
    case MicrofacetType::GGX: return "ggx";
    case MicrofacetType::Phong: return "phong";
  }
  return "?";
}

MicrofacetDistribution::MicrofacetDistribution(MicrofacetType type, float alphaU, float alphaV, bool sampleVisible)
    : type_(type), alphaU_(std::max(alphaU, 1e-4f)), alphaV_(std::max(alphaV, 1e-4f)),
      sampleVisible_(sampleVisible && type != MicrofacetType::Phong) {
  if (type_ == MicrofacetType::Phong) {
    // Phong exponent with the same appearance as Beckmann roughness alpha [W07 sec. 5.2].
    exponentU_ = std::max(2.f / (alphaU_ * alphaU_) - 2.f, 0.f);
    exponentV_ = std::max(2.f / (alphaV_ * alphaV_) - 2.f, 0.f);
  }
}

MicrofacetDistribution MicrofacetDistribution::scaled(float factor) const {
  return MicrofacetDistribution(type_, alphaU_ * factor, alphaV_ * factor, sampleVisible_);
}

float MicrofacetDistribution::phongExponent(const Vec3& m) const {
  const float s2 = m.x * m.x + m.y * m.y;
  if (isIsotropic() || s2 <= 1e-30f) return exponentU_;
  return (exponentU_ * m.x * m.x + exponentV_ * m.y * m.y) / s2;  // [AS00]
}

float MicrofacetDistribution::D(const Vec3& m) const {
  if (m.z <= 0.f) return 0.f;
  const float cos2 = m.z * m.z;
  // (x/alphaU)^2 + (y/alphaV)^2 = tan^2(theta) (cos^2 phi / alphaU^2 + sin^2 phi / alphaV^2) cos^2(theta)
  const float stretched = sqr(m.x / alphaU_) + sqr(m.y / alphaV_);
  float result = 0.f;
  switch (type_) {
    case MicrofacetType::Beckmann:  // [W07 eq. 33], anisotropic [H14 eq. 84]
      result = std::exp(-stretched / cos2) / (Pi * alphaU_ * alphaV_ * cos2 * cos2);
      break;
    case MicrofacetType::GGX:  // [W07 eq. 33 for GGX], anisotropic [H14 eq. 85], times cos^4 / cos^4
      result = 1.f / (Pi * alphaU_ * alphaV_ * sqr(stretched + cos2));
      break;
    case MicrofacetType::Phong: {  // [W07 eq. 30] with the exponent of [AS00]
      // cos^e as exp(e ln cos) with ln cos = ln(1 - sin^2) / 2 taken from the tangential
      // components: near the pole pow(m.z, e) would multiply the few-ulp relative error of the
      // float m.z by e (798 at alpha 0.05), while sin^2 keeps its relative accuracy there.
      const float sin2 = m.x * m.x + m.y * m.y;
      const float lnCos = sin2 < 0.5f ? 0.5f * std::log1p(-sin2) : std::log(m.z);
      result = std::sqrt((exponentU_ + 2.f) * (exponentV_ + 2.f)) * Inv2Pi * std::exp(phongExponent(m) * lnCos);
      break;
    }
  }
  return std::isfinite(result) ? result : 0.f;
}

float MicrofacetDistribution::projectedRoughnessTan(const Vec3& v) const {
  // alpha_o tan(theta) = sqrt(x^2 alphaU^2 + y^2 alphaV^2) / |z|  [H14 eq. 80 times tan(theta)]
  return std::sqrt(sqr(v.x * alphaU_) + sqr(v.y * alphaV_)) / std::abs(v.z);
}

float MicrofacetDistribution::smithLambda(const Vec3& v) const {
  const double r = projectedRoughnessTan(v);  // = 1 / a in [W07]
  if (r == 0.0) return 0.f;
  if (!std::isfinite(r)) return Infinity;
  if (type_ == MicrofacetType::GGX) return float(0.5 * (std::sqrt(1.0 + r * r) - 1.0));  // [H14 eq. 86]
  // Beckmann [W07 eq. 25 / H14 eq. 87] with erf(a) - 1 written as -erfc(a) to avoid
  // cancellation. Phong uses the Beckmann masking of the equivalent roughness [W07 sec. 5.2].
  const double a = 1.0 / r;
  return float(0.5 * (std::exp(-a * a) / (a * SqrtPi) - std::erfc(a)));
}

float MicrofacetDistribution::G1(const Vec3& v, const Vec3& m) const {
  if (glm::dot(v, m) * v.z <= 0.f) return 0.f;  // [W07 eq. 23]: chi+(v.m / v.n)
  return 1.f / (1.f + smithLambda(v));
}

Vec3 MicrofacetDistribution::sampleAll(const Point2& u) const {
  const float psi = 2.f * Pi * u.y;
  float phi = psi, cosTheta = 1.f;
  if (type_ == MicrofacetType::Phong) {
    // The azimuth marginal of [AS00] is proportional to 1 / ((eU+2) cos^2 + (eV+2) sin^2), whose
    // inverse CDF is tan(phi) = sqrt((eU+2)/(eV+2)) tan(psi), kept in psi's quadrant by atan2.
    if (!isIsotropic())
      phi = std::atan2(std::sqrt(exponentU_ + 2.f) * std::sin(psi), std::sqrt(exponentV_ + 2.f) * std::cos(psi));
    const float e = phongExponent(Vec3(std::cos(phi), std::sin(phi), 0.f));
    cosTheta = std::pow(u.x, 1.f / (e + 2.f));  // CDF of (e+2) cos^(e+1) in cos(theta) [W07 eq. 36]
  } else {
    // Azimuth marginal proportional to 1 / (cos^2/alphaU^2 + sin^2/alphaV^2):
    // tan(phi) = (alphaV / alphaU) tan(psi); then the 1D distribution with that azimuth's alpha.
    float alpha2 = alphaU_ * alphaU_;
    if (!isIsotropic()) {
      phi = std::atan2(alphaV_ * std::sin(psi), alphaU_ * std::cos(psi));
      alpha2 = 1.f / (sqr(std::cos(phi) / alphaU_) + sqr(std::sin(phi) / alphaV_));
    }
    const float tan2 = type_ == MicrofacetType::Beckmann
                           ? -alpha2 * std::log1p(-u.x)        // [W07 eq. 28]
                           : alpha2 * u.x / (1.f - u.x);       // [W07 eq. 35]
    cosTheta = 1.f / std::sqrt(1.f + tan2);
  }
  const float sinTheta = safeSqrt(1.f - cosTheta * cosTheta);
  return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

Vec3 MicrofacetDistribution::sampleVisibleNormal(const Vec3& wi, const Point2& u) const {
  // Stretch the configuration to alpha = 1 [HD14 sec. 4, step 1].
  const Vec3 ws = glm::normalize(Vec3(alphaU_ * wi.x, alphaV_ * wi.y, wi.z));
  if (type_ == MicrofacetType::GGX) {
    // [H18 listing 1]: for alpha = 1 the visible normals are the projection of a uniform disk
    // seen along ws onto the hemisphere; half the disk is squeezed by the hemisphere's shadow.
    const float lenSq = ws.x * ws.x + ws.y * ws.y;
    const Vec3 t1 = lenSq > 0.f ? Vec3(-ws.y, ws.x, 0.f) / std::sqrt(lenSq) : Vec3(1.f, 0.f, 0.f);
    const Vec3 t2 = glm::cross(ws, t1);
    const float r = std::sqrt(u.x), phi = 2.f * Pi * u.y;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1.f + ws.z);
    const float p2 = (1.f - s) * safeSqrt(1.f - p1 * p1) + s * r * std::sin(phi);
    const Vec3 nh = p1 * t1 + p2 * t2 + safeSqrt(1.f - p1 * p1 - p2 * p2) * ws;
    return glm::normalize(Vec3(alphaU_ * nh.x, alphaV_ * nh.y, std::max(0.f, nh.z)));  // unstretch
  }
  // Beckmann: sample visible slopes for alpha = 1 with ws along +x, rotate, unstretch [HD14].
  const double sinTheta = std::sqrt(double(ws.x) * ws.x + double(ws.y) * ws.y);
  double sx, sy;
  if (sinTheta < 1e-7) {
    // Normal incidence: all slopes are visible; |slope|^2 ~ Exp(1) for alpha = 1.
    const double r = std::sqrt(-std::log1p(-double(u.x))), phi = 2.0 * Pi * u.y;
    sx = r * std::cos(phi);
    sy = r * std::sin(phi);
  } else {
    const double x = sampleBeckmannVisibleSlopeX(ws.z / sinTheta, u.x);
    const double y = inverseErf(2.0 * u.y - 1.0);  // y is independent of x: N(0, 1/2)
    const double c = ws.x / sinTheta, s = ws.y / sinTheta;
    sx = c * x - s * y;
    sy = s * x + c * y;
  }
  sx *= alphaU_;
  sy *= alphaV_;
  return glm::normalize(Vec3(float(-sx), float(-sy), 1.f));  // slopes -> normal
}

float MicrofacetDistribution::pdfVisible(const Vec3& wi, const Vec3& m) const {
  if (wi.z == 0.f) return 0.f;
  return G1(wi, m) * std::abs(glm::dot(wi, m)) * D(m) / std::abs(wi.z);  // [HD14 eq. 2]
}

Vec3 MicrofacetDistribution::sample(const Vec3& wi, const Point2& u) const {
  if (!sampleVisible_) return sampleAll(u);
  return sampleVisibleNormal(wi.z < 0.f ? -wi : wi, u);
}

float MicrofacetDistribution::pdf(const Vec3& wi, const Vec3& m) const {
  if (!sampleVisible_) return pdfAll(m);
  return pdfVisible(wi.z < 0.f ? -wi : wi, m);
}

std::string MicrofacetDistribution::toString() const {
  std::ostringstream os;
  os << microfacetTypeName(type_) << "[alphaU=" << alphaU_ << ", alphaV=" << alphaV_
     << ", sampleVisible=" << (sampleVisible_ ? "true" : "false") << "]";
  return os.str();
}

MicrofacetDistribution MicrofacetSettings::at(const SurfaceInteraction& si) const {
  const float u = alphaU->evalFloat(si);
  const float v = isotropic() ? u : alphaV->evalFloat(si);
  return MicrofacetDistribution(type, u, v, sampleVisible);
}

std::string MicrofacetSettings::toString() const {
  std::string s = std::string("distribution=") + microfacetTypeName(type);
  if (isotropic()) s += ", alpha=" + alphaU->toString();
  else s += ", alphaU=" + alphaU->toString() + ", alphaV=" + alphaV->toString();
  return s + ", sampleVisible=" + (sampleVisible ? "true" : "false");
}

MicrofacetSettings readMicrofacetSettings(const Properties& props, bool allowAnisotropic) {
  MicrofacetSettings out;
  std::string name = props.getString("distribution", "beckmann");
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (name == "beckmann") out.type = MicrofacetType::Beckmann;
  else if (name == "ggx") out.type = MicrofacetType::GGX;
  else if (name == "phong" || name == "as") out.type = MicrofacetType::Phong;
  else
    props.fail("distribution", "unknown microfacet distribution \"" + name +
                                   "\"; the known ones are \"beckmann\", \"ggx\" and \"phong\" (alias \"as\")");

  // Mitsuba 0.6 reads alpha (default 0.1) first; alphaU and alphaV each default to it, so a
  // lone alphaU is anisotropic with alphaV = alpha, and alpha beside alphaU/alphaV is allowed.
  const bool hasU = props.has("alphaU"), hasV = props.has("alphaV");
  if ((hasU || hasV) && !allowAnisotropic)
    props.fail(hasU ? "alphaU" : "alphaV",
               "\"" + props.pluginType() + "\" supports only isotropic roughness; use \"alpha\"");
  const TexturePtr alpha = getTexture(props, "alpha", 0.1f);
  out.alphaU = hasU ? getTexture(props, "alphaU") : alpha;
  out.alphaV = hasV ? getTexture(props, "alphaV") : alpha;
  // Equal constant roughnesses are isotropic (Mitsuba shares one texture then).
  if (out.alphaU != out.alphaV && out.alphaU->isConstant() && out.alphaV->isConstant() &&
      out.alphaU->mean() == out.alphaV->mean())
    out.alphaV = out.alphaU;
  const std::pair<const char*, const TexturePtr*> given[] = {
      {"alpha", &alpha}, {"alphaU", &out.alphaU}, {"alphaV", &out.alphaV}};
  for (const auto& [key, texture] : given) {
    const Texture& t = **texture;
    if (props.has(key) && t.isConstant() && !(t.maximum() >= 0.f))
      props.fail(key, std::string("\"") + key + "\" must be a roughness >= 0");
  }
  out.sampleVisible = props.getBool("sampleVisible", true) && out.type != MicrofacetType::Phong;
  return out;
}

}  // namespace lp
