// Affine transforms with a cached inverse, composed in Mitsuba 0.6's order: each new
// operation inside <transform> is applied after (to the left of) the ones before it.
#pragma once
#include "core/math/vec.h"
#include <string>

namespace lp {

class Transform {
 public:
  Transform() : m_(1.f), inv_(1.f) {}
  explicit Transform(const Mat4& m);
  Transform(const Mat4& m, const Mat4& inv) : m_(m), inv_(inv) {}

  static Transform translate(const Vec3& v);
  static Transform scale(const Vec3& v);
  static Transform rotate(const Vec3& axis, float angleDegrees);
  // Mitsuba's lookat: camera looks along +z, +x is left = up x dir, +y is up.
  static Transform lookAt(const Point3& origin, const Point3& target, const Vec3& up);
  // 16 numbers in row-major order, as in Mitsuba's <matrix value="...">.
  static Transform fromRowMajor(const float values[16]);

  Transform operator*(const Transform& o) const { return Transform(m_ * o.m_, o.inv_ * inv_); }
  Transform inverse() const { return Transform(inv_, m_); }

  Point3 point(const Point3& p) const;
  Vec3 vector(const Vec3& v) const { return Vec3(m_ * Vec4(v, 0.f)); }
  // Normals transform with the inverse transpose.
  Normal3 normal(const Normal3& n) const { return Vec3(glm::transpose(inv_) * Vec4(n, 0.f)); }

  const Mat4& matrix() const { return m_; }
  const Mat4& inverseMatrix() const { return inv_; }
  bool isIdentity() const { return m_ == Mat4(1.f); }
  // Row-major, 4 rows; for logs and error messages.
  std::string toString() const;

 private:
  Mat4 m_, inv_;
};

}  // namespace lp
