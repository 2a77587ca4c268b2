// Fresnel equations and the mirror/refraction directions, in the local shading frame (normal +z).
// Shared by the smooth and the rough (microfacet) BSDFs.
#pragma once
#include "core/math/vec.h"

namespace lp {

// Unpolarised Fresnel reflectance of a smooth dielectric interface.
//   cosThetaI: cosine between the incident direction and the normal; negative when the light
//              arrives from the interior side.
//   eta:       interior IOR / exterior IOR.
//   cosThetaT: set to the signed cosine of the refracted direction (opposite sign to cosThetaI),
//              or 0 on total internal reflection (then the return value is 1).
float fresnelDielectric(float cosThetaI, float eta, float& cosThetaT);
inline float fresnelDielectric(float cosThetaI, float eta) {
  float unused;
  return fresnelDielectric(cosThetaI, eta, unused);
}

// Exact unpolarised Fresnel reflectance of a conductor with complex relative IOR eta + i k, per
// colour channel. cosThetaI is taken by absolute value. eta = 0, k = 1 gives a perfect mirror.
Spectrum fresnelConductor(float cosThetaI, const Spectrum& eta, const Spectrum& k);

// Mirror reflection about the normal in the local frame: (-x, -y, z).
inline Vec3 reflect(const Vec3& wi) { return {-wi.x, -wi.y, wi.z}; }

// Refraction of wi (pointing away from the surface) through the interface, in the local frame.
// cosThetaT comes from fresnelDielectric(); eta is interior/exterior as there.
inline Vec3 refract(const Vec3& wi, float cosThetaT, float eta) {
  // Snell's law: the tangential component scales by n_incident / n_transmitted.
  const float scale = cosThetaT < 0.f ? 1.f / eta : eta;
  return {-scale * wi.x, -scale * wi.y, cosThetaT};
}

// Hemispherical, cosine-weighted average of fresnelDielectric(cos, eta) over incident directions
// on the side where the relative IOR is eta: Fdr = integral_0^1 F(mu) 2 mu dmu. For eta < 1 it
// includes the totally internally reflected part. Computed numerically (composite Simpson).
float fresnelDiffuseReflectance(float eta);

}  // namespace lp
