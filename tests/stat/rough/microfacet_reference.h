// The microfacet BSDFs written out again from the paper, independently of core/bsdf/microfacet.cpp
// and the plugins, in double precision, for pinning the plugins' eval() to point values.
//
// Source: Walter, Marschner, Li, Torrance, "Microfacet Models for Refraction through Rough
// Surfaces", EGSR 2007 ([W07]). i and o point away from the surface, n = +z, and light travels
// from i to o. With h the microfacet normal:
//   reflection [W07 eqs. 13, 20]:   h_r = sign(i.n) (i + o) / |i + o|,
//                                   f_r = F(i, h_r) G(i, o, h_r) D(h_r) / (4 |i.n| |o.n|)
//   refraction [W07 eqs. 16, 21]:   h_t = -(eta_i i + eta_o o) / |eta_i i + eta_o o|,
//                                   f_t = |i.h_t| |o.h_t| / (|i.n| |o.n|)
//                                         * eta_o^2 (1 - F(i, h_t)) G(i, o, h_t) D(h_t) / (eta_i i.h_t + eta_o o.h_t)^2
// eta_i, eta_o are the indices on i's and o's sides, F the dielectric Fresnel reflectance at
// cos = |i.h| (or a conductor's), G(i, o, m) = G1(i, m) G1(o, m) [W07 eq. 23], and
//   Beckmann  D = chi+(m.n) exp(-tan^2 / alpha^2) / (pi alpha^2 cos^4)                 [W07 eq. 25]
//             G1 = chi+(v.m / v.n) 2 / (1 + erf(a) + exp(-a^2) / (a sqrt(pi))),  a = 1 / (alpha tan theta_v)
//             (the exact Smith form of W07 sec. 5.1, of which eq. 27 is a rational fit)
//   GGX       D = chi+(m.n) alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2)                  [W07 eq. 33]
//             G1 = chi+(v.m / v.n) 2 / (1 + sqrt(1 + alpha^2 tan^2 theta_v))          [W07 eq. 34]
//   Phong     D = chi+(m.n) (alpha_p + 2) / (2 pi) cos^alpha_p                       [W07 eq. 30]
//             with alpha_p = 2 / alpha^2 - 2 and the Beckmann G1 of alpha (W07 sec. 5.2 relates
//             the two by alpha_b = sqrt(2 / (alpha_p + 2)) and suggests Beckmann's G1 for Phong).
// Anisotropic roughness (alphaU along x, alphaV along y) follows Heitz, "Understanding the
// Masking-Shadowing Function", JCGT 2014: D with tan^2 (cos^2 phi / alphaU^2 + sin^2 phi /
// alphaV^2) in place of tan^2 / alpha^2 and 1 / (pi alphaU alphaV) in place of 1 / (pi alpha^2)
// (eqs. 84, 85); G1 with the projected roughness sqrt(cos^2 phi alphaU^2 + sin^2 phi alphaV^2) (eq. 80).
#pragma once
#include "stat/common/fresnel_reference.h"
#include <cmath>
#include <complex>
#include <string>

namespace lptest::microfacetref {

struct V3 {
  double x, y, z;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 normalized(V3 a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

constexpr double kPi = 3.14159265358979323846;

struct Distribution {
  enum Kind { Beckmann, GGX, Phong };
  Kind kind;
  double alphaU, alphaV;
  Distribution(const std::string& type, double u, double v)  // type: "beckmann", "ggx", "phong"
      : kind(type == "phong" ? Phong : type == "ggx" ? GGX : Beckmann), alphaU(u), alphaV(v) {}

  double D(V3 m) const {
    if (m.z <= 0.0) return 0.0;
    const double cos2 = m.z * m.z, sin2 = 1.0 - cos2;
    if (kind == Phong) {
      const double ep = 2.0 / (alphaU * alphaU) - 2.0;  // isotropic only
      return (ep + 2.0) / (2.0 * kPi) * std::pow(m.z, ep);
    }
    // tan^2 theta (cos^2 phi / alphaU^2 + sin^2 phi / alphaV^2) = (x^2 / alphaU^2 + y^2 / alphaV^2) / z^2
    const double t = sin2 > 0.0 ? (m.x * m.x / (alphaU * alphaU) + m.y * m.y / (alphaV * alphaV)) / cos2 : 0.0;
    const double norm = 1.0 / (kPi * alphaU * alphaV * cos2 * cos2);
    if (kind == Beckmann) return norm * std::exp(-t);
    return norm / ((1.0 + t) * (1.0 + t));  // GGX: alpha^2 / (alpha^2 + tan^2)^2 = 1 / (alpha^2 (1 + tan^2/alpha^2)^2)
  }

  double G1(V3 v, V3 m) const {
    if (dot(v, m) * v.z <= 0.0) return 0.0;  // chi+(v.m / v.n)
    const double sin2 = v.x * v.x + v.y * v.y;
    if (sin2 <= 0.0) return 1.0;
    const double tanTheta = std::sqrt(sin2) / std::abs(v.z);
    const double alpha = std::sqrt((v.x * v.x * alphaU * alphaU + v.y * v.y * alphaV * alphaV) / sin2);
    if (kind == GGX) return 2.0 / (1.0 + std::sqrt(1.0 + alpha * alpha * tanTheta * tanTheta));
    const double a = 1.0 / (alpha * tanTheta);
    return 2.0 / (1.0 + std::erf(a) + std::exp(-a * a) / (a * std::sqrt(kPi)));
  }
};

// Dielectric Fresnel reflectance for light arriving at cos |i.h| from the side with index etaI.
inline double fresnelDielectric(double cosI, double etaI, double etaO) {
  return fresnelref::byAmplitudes(std::abs(cosI), etaO / etaI).unpolarised();
}

// f_r of [W07 eq. 20] for a given Fresnel value function of |i.h|.
template <typename Fresnel>
double reflection(const Distribution& d, V3 i, V3 o, Fresnel F) {
  if (i.z * o.z <= 0.0) return 0.0;
  V3 h = normalized(i + o);
  if (i.z < 0.0) h = -1.0 * h;  // sign(i.n): the facet normal faces i's side ...
  if (h.z < 0.0) h = -1.0 * h;  // ... and D is the density of normals on the +z side
  return F(std::abs(dot(i, h))) * d.G1(i, h) * d.G1(o, h) * d.D(h) / (4.0 * std::abs(i.z) * std::abs(o.z));
}

// f_t of [W07 eq. 21] for light from i (index etaI) to o (index etaO).
inline double refraction(const Distribution& d, V3 i, V3 o, double etaI, double etaO) {
  if (i.z * o.z >= 0.0) return 0.0;
  const V3 h = normalized(-1.0 * (etaI * i + etaO * o));  // [W07 eq. 16]
  const double ih = dot(i, h), oh = dot(o, h);
  const double denom = etaI * ih + etaO * oh;
  const double F = fresnelDielectric(ih, etaI, etaO);
  return std::abs(ih) * std::abs(oh) / (std::abs(i.z) * std::abs(o.z)) * etaO * etaO * (1.0 - F) * d.G1(i, h) *
         d.G1(o, h) * d.D(h) / (denom * denom);
}

}  // namespace lptest::microfacetref
