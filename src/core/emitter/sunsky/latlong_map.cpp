#include "core/emitter/sunsky/latlong_map.h"
#include "core/error.h"
#include <cmath>

namespace lp {

LatLongMap::LatLongMap(Image radiance, const Transform& toWorld, float scale)
    : grid_(std::move(radiance)), toWorld_(toWorld), scale_(scale) {
  const int w = grid_.width(), h = grid_.height();
  if (w < 1 || h < 1) throw LoadError("an environment map needs at least one texel");

  // Luminance per texel (clamped at zero: negative data cannot be sampled).
  std::vector<float> lum(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) lum[size_t(y) * w + x] = std::max(0.f, luminance(texelRadiance(x, y)));

  // Sampling weight of a cell: the largest luminance among the texels the bilinear
  // reconstruction reads inside it (the 3 x 3 neighbourhood; u wraps, v clamps), so the density
  // is positive wherever eval() can be (the same idea as pbrt-v4's piecewise-constant
  // approximation of a bilinear image, Pharr et al., PBRT 4th ed., section 12.5.3). The
  // sin(theta) of the row centre accounts for the shrinking solid angle of rows near the poles.
  std::vector<float> weights(size_t(w) * h);
  for (int y = 0; y < h; ++y) {
    const float sinTheta = std::sin(Pi * (float(y) + 0.5f) / float(h));
    for (int x = 0; x < w; ++x) {
      float m = 0.f;
      for (int dy = -1; dy <= 1; ++dy) {
        const int yy = std::clamp(y + dy, 0, h - 1);
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = ((x + dx) % w + w) % w;
          m = std::max(m, lum[size_t(yy) * w + xx]);
        }
      }
      weights[size_t(y) * w + x] = m * sinTheta;
    }
  }
  distribution_ = Distribution2D(weights, w, h);

  // Solid angle of a texel row: (2 pi / w) * (cos(theta0) - cos(theta1)).
  double sums[3] = {0, 0, 0};
  for (int y = 0; y < h; ++y) {
    const double t0 = Pi * double(y) / h, t1 = Pi * double(y + 1) / h;
    const double texelSolidAngle = (2.0 * Pi / w) * (std::cos(t0) - std::cos(t1));
    for (int x = 0; x < w; ++x) {
      const Spectrum L = texelRadiance(x, y);
      for (int c = 0; c < 3; ++c) sums[c] += double(L[c]) * texelSolidAngle;
    }
  }
  integral_ = Spectrum(float(sums[0]), float(sums[1]), float(sums[2]));
}

Spectrum LatLongMap::texelRadiance(int x, int y) const {
  float texel[4];
  grid_.fetch(x, y, WrapMode::Repeat, WrapMode::Clamp, texel);
  return (grid_.channels() >= 3 ? Spectrum(texel[0], texel[1], texel[2]) : Spectrum(texel[0])) * scale_;
}

Point2 LatLongMap::directionToUv(const Vec3& d) {
  float u = std::atan2(d.x, -d.z) * Inv2Pi;
  if (u < 0.f) u += 1.f;
  const float v = std::acos(std::clamp(d.y, -1.f, 1.f)) * InvPi;
  return {u, v};
}

Vec3 LatLongMap::uvToDirection(const Point2& uv) {
  const float phi = 2.f * Pi * uv.x, theta = Pi * uv.y;
  const float sinTheta = std::sin(theta);
  return {std::sin(phi) * sinTheta, std::cos(theta), -std::cos(phi) * sinTheta};
}

Spectrum LatLongMap::eval(const Vec3& toSky) const {
  const Vec3 local = glm::normalize(toWorld_.inverse().vector(toSky));
  float texel[4];
  grid_.bilinear(directionToUv(local), WrapMode::Repeat, WrapMode::Clamp, texel);
  const Spectrum L = grid_.channels() >= 3 ? Spectrum(texel[0], texel[1], texel[2]) : Spectrum(texel[0]);
  return L * scale_;
}

float LatLongMap::pdfFromUv(const Point2& uv, float sinTheta) const {
  // The map (u, v) -> direction has Jacobian |dω / du dv| = 2 pi^2 sin(theta).
  if (!(sinTheta > 0.f)) return 0.f;
  return distribution_.pdf(uv) / (2.f * Pi * Pi * sinTheta);
}

Vec3 LatLongMap::sample(const Point2& u, float& pdf) const {
  float pdfUv = 0.f;
  const Point2 uv = distribution_.sample(u, pdfUv);
  const Vec3 local = uvToDirection(uv);
  const float sinTheta = std::sin(Pi * uv.y);
  pdf = (pdfUv > 0.f && sinTheta > 0.f) ? pdfUv / (2.f * Pi * Pi * sinTheta) : 0.f;
  return glm::normalize(toWorld_.vector(local));
}

float LatLongMap::pdf(const Vec3& toSky) const {
  const Vec3 local = glm::normalize(toWorld_.inverse().vector(toSky));
  const Point2 uv = directionToUv(local);
  return pdfFromUv(uv, safeSqrt(1.f - local.y * local.y));
}

}  // namespace lp
