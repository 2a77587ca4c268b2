// <transform> children: translate, rotate, scale, matrix, lookat. Mitsuba 0.6 applies each
// operation after the ones before it, so the result is T = op_n * ... * op_2 * op_1.
#include "core/xml/values.h"
#include <algorithm>
#include <cmath>
#include <string>

namespace lp::xml {

namespace {
// translate/rotate/scale take x, y, z attributes or value="x y z" (never both).
Vec3 readComponents(const Element& e, float fallback) {
  if (e.has("value") && (e.has("x") || e.has("y") || e.has("z")))
    e.failAt("value", e.describe() + " takes either value or x, y, z, not both");
  if (e.has("value")) return e.vector3("value");
  return Vec3(float(e.number("x", fallback)), float(e.number("y", fallback)), float(e.number("z", fallback)));
}

Transform readScale(const Element& e) {
  e.allowAttributes({"value", "x", "y", "z"});
  Vec3 s;
  if (e.has("value") && !(e.has("x") || e.has("y") || e.has("z"))) {
    const auto v = e.numbers("value", {1, 3});
    s = v.size() == 1 ? Vec3(float(v[0])) : Vec3(float(v[0]), float(v[1]), float(v[2]));
  } else {
    s = readComponents(e, 1.f);
  }
  if (s.x == 0.f || s.y == 0.f || s.z == 0.f) e.fail(e.describe() + " has a zero scale factor, which cannot be inverted");
  return Transform::scale(s);
}

Transform readRotate(const Element& e) {
  e.allowAttributes({"value", "x", "y", "z", "angle"});
  const Vec3 axis = readComponents(e, 0.f);
  if (glm::dot(axis, axis) == 0.f) e.fail(e.describe() + " needs a non-zero rotation axis (x, y, z or value)");
  return Transform::rotate(axis, float(e.number("angle")));
}

Transform readMatrix(const Element& e) {
  e.allowAttributes({"value"});
  const auto v = e.numbers("value", {16, 9});
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if (v.size() == 16) {
    for (int i = 0; i < 16; ++i) m[i] = float(v[i]);
  } else {  // a 3x3 linear part, row-major
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r * 4 + c] = float(v[r * 3 + c]);
  }
  const Transform t = Transform::fromRowMajor(m);
  const float det = glm::determinant(t.matrix());
  if (!std::isfinite(det) || det == 0.f) e.failAt("value", e.describe() + " is a singular matrix");
  return t;
}

// Without `up`, the camera's up is the world +Y made perpendicular to the view direction
// (or +Z when looking straight along Y).
Vec3 defaultUp(const Vec3& dir) {
  const Vec3 axis = std::abs(dir.y) < 0.999f ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
  return glm::normalize(axis - glm::dot(axis, dir) * dir);
}

Transform readLookAt(const Element& e) {
  e.allowAttributes({"origin", "target", "up"});
  const Point3 origin = e.vector3("origin"), target = e.vector3("target");
  const Vec3 forward = target - origin;
  if (glm::dot(forward, forward) == 0.f) e.fail(e.describe() + ": origin and target are the same point");
  const Vec3 dir = glm::normalize(forward);
  const Vec3 up = e.has("up") ? e.vector3("up") : defaultUp(dir);
  const Vec3 side = glm::cross(up, dir);
  // Written so that a zero up (0 < 0 is false) and a non-finite one fail too.
  if (!(glm::dot(side, side) > 1e-12f * glm::dot(up, up)))
    e.failAt("up", e.describe() + ": up is zero or parallel to the view direction");
  return Transform::lookAt(origin, target, up);
}
// The whole transform, checked once it is complete (each operation alone can be fine while
// their product is not: two scales of 1e-30 underflow to a singular matrix): finite entries, an
// invertible linear part, and a condition number (infinity norm) within what 32-bit floats
// resolve, so that the inverse, which normals and sensors use, is meaningful.
void checkComplete(const Element& e, const Transform& t) {
  const glm::mat4& m = t.matrix();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) e.fail(e.describe() + " is not finite (its operations overflow a 32-bit float)");
  const glm::dmat3 linear = glm::dmat3(glm::dmat4(m));
  const double det = glm::determinant(linear);
  auto normInf = [](const glm::dmat3& a) {
    double n = 0;
    for (int r = 0; r < 3; ++r) n = std::max(n, std::abs(a[0][r]) + std::abs(a[1][r]) + std::abs(a[2][r]));
    return n;
  };
  const double n = normInf(linear);
  // |det| against the norm cubed: a scale-free test for a singular (or underflowed) matrix.
  if (!(std::abs(det) > 1e-21 * n * n * n) || !(n > 1e-30))
    e.fail(e.describe() + " is singular (it collapses space onto a plane, a line or a point)");
  const double condition = n * normInf(glm::inverse(linear));
  if (!(condition <= 1e7))
    e.fail(e.describe() + " is too badly conditioned for 32-bit floats (condition number " + std::to_string(condition) +
           ", at most 1e7)");
}
}  // namespace

Transform readTransform(const Element& transformElement) {
  Transform result;
  for (const Element& e : transformElement.children()) {
    e.requireEmpty();
    const std::string tag = e.tag();
    Transform op;
    if (tag == "translate") {
      e.allowAttributes({"value", "x", "y", "z"});
      op = Transform::translate(readComponents(e, 0.f));
    } else if (tag == "rotate") {
      op = readRotate(e);
    } else if (tag == "scale") {
      op = readScale(e);
    } else if (tag == "matrix") {
      op = readMatrix(e);
    } else if (tag == "lookat") {
      op = readLookAt(e);
    } else {
      e.fail("unknown tag <" + tag + "> inside <transform> (expected translate, rotate, scale, matrix or lookat)");
    }
    result = op * result;
  }
  checkComplete(transformElement, result);
  return result;
}

}  // namespace lp::xml
