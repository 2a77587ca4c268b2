#include "core/math/transform.h"
#include <sstream>

namespace lp {

Transform::Transform(const Mat4& m) : m_(m), inv_(glm::inverse(m)) {}

Transform Transform::translate(const Vec3& v) {
  Mat4 m(1.f), inv(1.f);
  m[3] = Vec4(v, 1.f);
  inv[3] = Vec4(-v, 1.f);
  return Transform(m, inv);
}

Transform Transform::scale(const Vec3& v) {
  Mat4 m(1.f), inv(1.f);
  for (int i = 0; i < 3; ++i) {
    m[i][i] = v[i];
    inv[i][i] = 1.f / v[i];
  }
  return Transform(m, inv);
}

// Rodrigues' rotation formula; the inverse of a rotation is its transpose.
Transform Transform::rotate(const Vec3& axisIn, float angleDegrees) {
  const Vec3 a = glm::normalize(axisIn);
  const double rad = double(angleDegrees) * 3.14159265358979323846 / 180.0;
  const float s = float(std::sin(rad)), c = float(std::cos(rad));
  Mat4 m(1.f);
  // glm is column-major: m[col][row].
  m[0][0] = a.x * a.x + (1 - a.x * a.x) * c;
  m[1][0] = a.x * a.y * (1 - c) - a.z * s;
  m[2][0] = a.x * a.z * (1 - c) + a.y * s;
  m[0][1] = a.x * a.y * (1 - c) + a.z * s;
  m[1][1] = a.y * a.y + (1 - a.y * a.y) * c;
  m[2][1] = a.y * a.z * (1 - c) - a.x * s;
  m[0][2] = a.x * a.z * (1 - c) - a.y * s;
  m[1][2] = a.y * a.z * (1 - c) + a.x * s;
  m[2][2] = a.z * a.z + (1 - a.z * a.z) * c;
  return Transform(m, glm::transpose(m));
}

Transform Transform::lookAt(const Point3& origin, const Point3& target, const Vec3& up) {
  const Vec3 dir = glm::normalize(target - origin);
  const Vec3 left = glm::normalize(glm::cross(glm::normalize(up), dir));
  const Vec3 newUp = glm::cross(dir, left);
  Mat4 m(1.f);
  m[0] = Vec4(left, 0.f);
  m[1] = Vec4(newUp, 0.f);
  m[2] = Vec4(dir, 0.f);
  m[3] = Vec4(origin, 1.f);
  return Transform(m);
}

Transform Transform::fromRowMajor(const float v[16]) {
  Mat4 m;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) m[col][row] = v[row * 4 + col];
  return Transform(m);
}

Point3 Transform::point(const Point3& p) const {
  const Vec4 r = m_ * Vec4(p, 1.f);
  return r.w == 1.f ? Vec3(r) : Vec3(r) / r.w;
}

std::string Transform::toString() const {
  std::ostringstream os;
  os << "[";
  for (int row = 0; row < 4; ++row) {
    os << (row ? "; " : "");
    for (int col = 0; col < 4; ++col) os << (col ? " " : "") << m_[col][row];
  }
  os << "]";
  return os.str();
}

}  // namespace lp
