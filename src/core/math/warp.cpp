#include "core/math/warp.h"

namespace lp::warp {

Point2 squareToUniformDisk(const Point2& u) {
  const float x = 2.f * u.x - 1.f, y = 2.f * u.y - 1.f;
  if (x == 0.f && y == 0.f) return {0.f, 0.f};
  float r, theta;
  if (std::abs(x) > std::abs(y)) {
    r = x;
    theta = (Pi / 4.f) * (y / x);
  } else {
    r = y;
    theta = Pi / 2.f - (Pi / 4.f) * (x / y);
  }
  return {r * std::cos(theta), r * std::sin(theta)};
}

Vec3 squareToCosineHemisphere(const Point2& u) {
  const Point2 d = squareToUniformDisk(u);
  const float z = safeSqrt(1.f - d.x * d.x - d.y * d.y);
  return {d.x, d.y, z};
}

Vec3 squareToUniformHemisphere(const Point2& u) {
  const float z = u.x;
  const float r = safeSqrt(1.f - z * z);
  const float phi = 2.f * Pi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3 squareToUniformSphere(const Point2& u) {
  const float z = 1.f - 2.f * u.x;
  const float r = safeSqrt(1.f - z * z);
  const float phi = 2.f * Pi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3 squareToUniformCone(const Point2& u, float cosThetaMax) {
  const float cosTheta = (1.f - u.x) + u.x * cosThetaMax;
  const float sinTheta = safeSqrt(1.f - cosTheta * cosTheta);
  const float phi = 2.f * Pi * u.y;
  return {std::cos(phi) * sinTheta, std::sin(phi) * sinTheta, cosTheta};
}

Point2 squareToUniformTriangle(const Point2& u) {
  const float su0 = std::sqrt(u.x);
  return {1.f - su0, u.y * su0};
}

}  // namespace lp::warp
