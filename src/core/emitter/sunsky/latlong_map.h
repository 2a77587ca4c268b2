// A latitude-longitude environment image with luminance importance sampling: the machinery
// behind `envmap` and the baked `sunsky`.
//
// Orientation (Mitsuba 0.6's envmap): in the emitter's local frame +Y is up. Image column u in
// [0,1) is the azimuth phi = 2 pi u and image row v in [0,1] (row 0 = top of the file) is the
// polar angle theta = pi v measured from +Y, so the direction towards the sky is
//     d = (sin(phi) sin(theta), cos(theta), -cos(phi) sin(theta)),
// i.e. u = 0 looks along -Z, u = 1/4 along +X, u = 1/2 along +Z, u = 3/4 along -X; the top row
// is +Y, the bottom row -Y. toWorld rotates this frame into the scene.
#pragma once
#include "core/image/image.h"
#include "core/math/distribution.h"
#include "core/math/transform.h"
#include "core/texture/bitmap_texels.h"

namespace lp {

class LatLongMap {
 public:
  LatLongMap() = default;
  // `radiance` is linear RGB (or grey); `scale` multiplies it; toWorld must be a rotation.
  LatLongMap(Image radiance, const Transform& toWorld, float scale);

  static Point2 directionToUv(const Vec3& local);
  static Vec3 uvToDirection(const Point2& uv);

  // Radiance arriving from world direction `toSky` (bilinear between texel centres, u wraps
  // around, v clamps at the poles).
  Spectrum eval(const Vec3& toSky) const;
  // A world direction towards the sky, with its density per unit solid angle (0 on failure).
  Vec3 sample(const Point2& u, float& pdf) const;
  float pdf(const Vec3& toSky) const;
  // Integral of the radiance over the sphere of directions (texel values times their solid
  // angles), per channel.
  Spectrum integral() const { return integral_; }

  int width() const { return grid_.width(); }
  int height() const { return grid_.height(); }
  float scale() const { return scale_; }
  const Transform& toWorld() const { return toWorld_; }

 private:
  Spectrum texelRadiance(int x, int y) const;
  float pdfFromUv(const Point2& uv, float sinTheta) const;

  TexelGrid grid_;
  Distribution2D distribution_;
  Transform toWorld_;
  float scale_ = 1.f;
  Spectrum integral_{0.f};
};

}  // namespace lp
