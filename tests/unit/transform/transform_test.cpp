// core/math/transform.h against hand-computed matrices: the elementary transforms, their
// inverses, composition order, normals, Mitsuba's lookat frame and row-major matrices.
#include "core/math/transform.h"
#include <array>
#include <gtest/gtest.h>

using namespace lp;

namespace {
void expectRowMajor(const Mat4& m, const std::array<float, 16>& expected, float tol = 1e-6f) {
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      EXPECT_NEAR(m[col][row], expected[row * 4 + col], tol) << "row " << row << " col " << col;
}
void expectVec(const Vec3& v, float x, float y, float z, float tol = 1e-6f) {
  EXPECT_NEAR(v.x, x, tol);
  EXPECT_NEAR(v.y, y, tol);
  EXPECT_NEAR(v.z, z, tol);
}
void expectInverse(const Transform& t) {
  const Mat4 a = t.matrix() * t.inverseMatrix(), b = t.inverseMatrix() * t.matrix();
  expectRowMajor(a, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 1e-5f);
  expectRowMajor(b, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 1e-5f);
}
}  // namespace

TEST(Transform, DefaultIsIdentity) {
  const Transform t;
  EXPECT_TRUE(t.isIdentity());
  expectVec(t.point(Point3(1, 2, 3)), 1, 2, 3);
}

TEST(Transform, TranslateMovesPointsNotVectors) {
  const Transform t = Transform::translate(Vec3(1, -2, 3));
  expectRowMajor(t.matrix(), {1, 0, 0, 1, 0, 1, 0, -2, 0, 0, 1, 3, 0, 0, 0, 1});
  expectVec(t.point(Point3(1, 1, 1)), 2, -1, 4);
  expectVec(t.vector(Vec3(1, 1, 1)), 1, 1, 1);
  expectVec(t.normal(Vec3(0, 0, 1)), 0, 0, 1);
  expectInverse(t);
  EXPECT_FALSE(t.isIdentity());
}

TEST(Transform, ScaleAndItsInverse) {
  const Transform t = Transform::scale(Vec3(2, 4, -0.5f));
  expectRowMajor(t.matrix(), {2, 0, 0, 0, 0, 4, 0, 0, 0, 0, -0.5f, 0, 0, 0, 0, 1});
  expectRowMajor(t.inverseMatrix(), {0.5f, 0, 0, 0, 0, 0.25f, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1});
  expectVec(t.inverse().point(Point3(2, 4, -0.5f)), 1, 1, 1);
}

TEST(Transform, RotateIsRightHandedInDegrees) {
  expectRowMajor(Transform::rotate(Vec3(0, 0, 1), 90).matrix(), {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  expectRowMajor(Transform::rotate(Vec3(1, 0, 0), 90).matrix(), {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1});
  expectRowMajor(Transform::rotate(Vec3(0, 1, 0), 90).matrix(), {0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1});
  // The axis need not be normalised.
  expectVec(Transform::rotate(Vec3(0, 0, 5), 180).point(Point3(1, 0, 0)), -1, 0, 0);
}

TEST(Transform, RotateAboutTheDiagonalCyclesTheAxes) {
  // 120 degrees about (1,1,1) maps x -> y -> z -> x.
  const Transform t = Transform::rotate(Vec3(1, 1, 1), 120);
  expectVec(t.vector(Vec3(1, 0, 0)), 0, 1, 0, 1e-6f);
  expectVec(t.vector(Vec3(0, 1, 0)), 0, 0, 1, 1e-6f);
  expectVec(t.vector(Vec3(1, 1, 1)), 1, 1, 1, 1e-6f);
  expectInverse(t);
}

TEST(Transform, CompositionAppliesTheRightOperandFirst) {
  const Transform s = Transform::scale(Vec3(2)), tr = Transform::translate(Vec3(1, 0, 0));
  expectVec((s * tr).point(Point3(0)), 2, 0, 0);  // translate, then scale
  expectVec((tr * s).point(Point3(0)), 1, 0, 0);  // scale, then translate
  const Transform r = Transform::rotate(Vec3(0, 0, 1), 90);
  const Transform all = tr * r * s;
  expectVec(all.point(Point3(1, 0, 0)), 1, 2, 0);
  expectRowMajor(all.matrix(), {0, -2, 0, 1, 2, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1});
  expectInverse(all);
  expectVec(all.inverse().point(Point3(1, 2, 0)), 1, 0, 0, 1e-6f);
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
  const Transform t = Transform::scale(Vec3(4, 1, 1));
  // The plane x + y = 0 holds (1,-1,0); its normal (1,1,0) must become perpendicular to (4,-1,0).
  const Vec3 tangent = t.vector(Vec3(1, -1, 0));
  const Vec3 n = t.normal(Vec3(1, 1, 0));
  EXPECT_NEAR(glm::dot(tangent, n), 0.f, 1e-6f);
  expectVec(n, 0.25f, 1, 0);
}

TEST(Transform, LookAtUsesMitsubasFrame) {
  // dir = +x; left = normalize(up x dir) = (0,0,1) x (1,0,0) = (0,1,0); up' = dir x left = (0,0,1).
  const Transform t = Transform::lookAt(Point3(1, 2, 3), Point3(5, 2, 3), Vec3(0, 0, 2));
  expectRowMajor(t.matrix(), {0, 0, 1, 1, 1, 0, 0, 2, 0, 1, 0, 3, 0, 0, 0, 1});
  expectVec(t.point(Point3(0, 0, 1)), 2, 2, 3);
  expectInverse(t);
  // An up that is not perpendicular to the view direction is orthogonalised: dir = +z, left =
  // y x z = +x, up' = +y, the identity frame.
  const Transform skew = Transform::lookAt(Point3(0), Point3(0, 0, 1), Vec3(0, 1, 1));
  expectRowMajor(skew.matrix(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

TEST(Transform, FromRowMajorReadsRowsFirst) {
  const float v[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 0, 1};
  const Transform t = Transform::fromRowMajor(v);
  EXPECT_EQ(t.matrix()[3][0], 4.f);  // glm is column-major: [col][row]
  EXPECT_EQ(t.matrix()[0][1], 5.f);
  expectVec(t.point(Point3(0)), 4, 8, 12);
  expectVec(t.point(Point3(1, 0, 0)), 5, 13, 21);
  EXPECT_EQ(t.toString(), "[1 2 3 4; 5 6 7 8; 9 10 11 12; 0 0 0 1]");
}

TEST(Transform, ProjectivePointsAreDividedByW) {
  const float v[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0};  // w' = z
  const Transform t(Transform::fromRowMajor(v).matrix(), Mat4(1.f));
  expectVec(t.point(Point3(2, 4, 2)), 1, 2, 1);
}
