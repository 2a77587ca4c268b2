// Energy transmitted through a rough dielectric interface, for roughplastic's diffuse base.
//
// Mitsuba 0.6's roughplastic scales its diffuse layer by the "rough transmittance": the share of
// the power arriving at cos(theta) that the microfacet interface (Walter et al. 2007, eq. 21)
// transmits into the other side,
//   T(theta_i) = integral over the transmitted hemisphere of f_t(wi, wo) |cos(theta_o)| dwo
//              = E_{m ~ D_wi} [ (1 - F(wi.m)) G1(wo(m), m) ],
// where D_wi is the distribution of visible normals (Heitz and d'Eon 2014, eq. 2) and wo(m) the
// direction refracted by m. It is below 1 - R(theta) because the separable Smith term also
// removes energy. Mitsuba ships this as a precomputed data file; we cannot, so this file
// computes it by quadrature when a material is built and keeps a small table per material.
//
// Quadrature: m is parametrised by the inverse CDF u of D(m) cos(theta_m) (so D cos dm = du dphi /
// 2 pi), a substitution u(s) removes the growth of the visibility factor at grazing normals, and
// Gauss-Legendre rules are applied in s and in phi over [0, pi] (the integrand is symmetric in
// phi for an isotropic distribution and wi in the xz-plane).
#pragma once
#include "core/bsdf/microfacet.h"
#include <vector>

namespace lp {

// T(theta_i) for light arriving from the side where the relative IOR is `eta` (IOR of the far
// side / IOR of the light's side; eta < 1 allows total internal reflection). `resolution`
// is the number of Gauss nodes per dimension. The distribution must be isotropic.
double roughTransmittance(const MicrofacetDistribution& distr, float eta, double cosThetaI, int resolution = 48);

// Cosine-weighted hemispherical mean 2 * integral_0^1 T(mu) mu dmu (1 minus the rough analogue of
// the diffuse Fresnel reflectance Fdr), integrated in mu on either side of the critical angle.
double roughDiffuseTransmittance(const MicrofacetDistribution& distr, float eta, int resolution = 48,
                                 int muNodes = 20);

// T(cos theta) and the diffuse transmittance tabulated for one distribution type and eta, over a
// range of roughness (one node for a constant roughness). Lookups use Catmull-Rom splines in
// cos(theta)^(1/4), where T is well behaved near grazing angles, and linear interpolation in
// sqrt(alpha - alphaMin) over the roughness nodes. Measured accuracy against a 200^2-node
// quadrature: 3e-4 for eta > 1; for eta < 1 the curve has a kink at the critical angle that the
// spline rounds off (errors up to 3e-3 near it), which is why roughplastic uses only the diffuse
// value (accurate to 3e-4) on the interior side.
class RoughTransmittanceTable {
 public:
  // withCurve = false computes only the diffuse transmittance (roughplastic's interior side).
  RoughTransmittanceTable(MicrofacetType type, float eta, float alphaMin, float alphaMax, bool withCurve = true);

  float eval(float cosTheta, float alpha) const;
  float evalDiffuse(float alpha) const;
  size_t alphaNodeCount() const { return alphas_.size(); }

  static constexpr int CosNodes = 64;
  static constexpr int AlphaNodes = 16;  // when the roughness is textured

 private:
  // The two roughness nodes around alpha and the weight of the upper one.
  void bracket(float alpha, size_t& lower, float& weight) const;

  MicrofacetType type_;
  float eta_;
  std::vector<float> alphas_;
  std::vector<std::vector<float>> curves_;  // [alpha node][cos node], cos = (k / (CosNodes-1))^4
  std::vector<float> diffuse_;              // [alpha node]
};

}  // namespace lp
