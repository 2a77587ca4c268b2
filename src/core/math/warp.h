// Square-to-domain warps, each with its density in the measure of the target domain.
#pragma once
#include "core/math/vec.h"

namespace lp::warp {

// Concentric map of Shirley and Chiu, "A Low Distortion Map Between Disk and Square", JGT 1997.
Point2 squareToUniformDisk(const Point2& u);
inline float squareToUniformDiskPdf() { return InvPi; }

// Malley's method: project the concentric disk onto the hemisphere; pdf = cos(theta) / pi.
Vec3 squareToCosineHemisphere(const Point2& u);
inline float squareToCosineHemispherePdf(const Vec3& v) { return v.z > 0.f ? v.z * InvPi : 0.f; }

Vec3 squareToUniformHemisphere(const Point2& u);
inline float squareToUniformHemispherePdf(const Vec3& v) { return v.z > 0.f ? Inv2Pi : 0.f; }

Vec3 squareToUniformSphere(const Point2& u);
inline float squareToUniformSpherePdf() { return Inv4Pi; }

// Uniform directions in the cone around +z with cos(theta) >= cosThetaMax.
Vec3 squareToUniformCone(const Point2& u, float cosThetaMax);
inline float squareToUniformConePdf(float cosThetaMax) { return 1.f / (2.f * Pi * (1.f - cosThetaMax)); }
// The density of the same cone given by its height h = 1 - cos(theta_max), for narrow cones:
// cos(theta_max) itself rounds to 1 in float once theta_max < ~3e-4 (a small sphere seen from
// afar), where h is still exact (h = sin^2 / (1 + cos)). The sphere samples such cones itself,
// in double (shape/sphere.cpp).
inline float uniformConeOfHeightPdf(float h) { return 1.f / (2.f * Pi * h); }

// Uniform barycentrics (b0, b1) on a triangle (Pharr et al., PBRT 3rd ed., 13.6.5).
Point2 squareToUniformTriangle(const Point2& u);

}  // namespace lp::warp
