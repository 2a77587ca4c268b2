// Orthonormal shading basis. Local coordinates have the normal on +z.
#pragma once
#include "core/math/vec.h"

namespace lp {

// Branchless orthonormal basis from a unit vector: Duff et al., "Building an Orthonormal Basis,
// Revisited", JCGT 6(1), 2017, listing 3.
inline void coordinateSystem(const Vec3& n, Vec3& s, Vec3& t) {
  const float sign = std::copysign(1.f, n.z);
  const float a = -1.f / (sign + n.z);
  const float b = n.x * n.y * a;
  s = Vec3(1.f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  t = Vec3(b, sign + n.y * n.y * a, -n.y);
}

struct Frame {
  Vec3 s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};
  Frame() = default;
  explicit Frame(const Vec3& normal) : n(normal) { coordinateSystem(n, s, t); }
  Frame(const Vec3& s_, const Vec3& t_, const Vec3& n_) : s(s_), t(t_), n(n_) {}
  Vec3 toLocal(const Vec3& v) const { return {glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)}; }
  Vec3 toWorld(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }

  static float cosTheta(const Vec3& v) { return v.z; }
  static float cos2Theta(const Vec3& v) { return v.z * v.z; }
  static float sin2Theta(const Vec3& v) { return std::max(0.f, 1.f - v.z * v.z); }
  static float sinTheta(const Vec3& v) { return std::sqrt(sin2Theta(v)); }
  static float tanTheta(const Vec3& v) { return sinTheta(v) / v.z; }
  static float tan2Theta(const Vec3& v) { return sin2Theta(v) / (v.z * v.z); }
  static float cosPhi(const Vec3& v) {
    float st = sinTheta(v);
    return st == 0.f ? 1.f : std::clamp(v.x / st, -1.f, 1.f);
  }
  static float sinPhi(const Vec3& v) {
    float st = sinTheta(v);
    return st == 0.f ? 0.f : std::clamp(v.y / st, -1.f, 1.f);
  }
};

}  // namespace lp
