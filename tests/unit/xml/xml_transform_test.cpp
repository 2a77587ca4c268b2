// <transform> children against hand-computed matrices. Mitsuba 0.6 order: every operation is
// applied after the ones above it, T = op_n * ... * op_1.
#include "xml_test_util.h"

using namespace lp;
using lptest::parseSnippet;

namespace {
Transform transformOf(const std::string& ops) {
  const auto root = parseSnippet("<shape type=\"cube\"><transform name=\"toWorld\">\n" + ops + "\n</transform></shape>");
  return root->children.at(0).node->props.getTransform("toWorld");
}

void expectRowMajor(const Transform& t, const std::array<float, 16>& expected) {
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      EXPECT_NEAR(t.matrix()[col][row], expected[row * 4 + col], 1e-6f) << "row " << row << " col " << col;
  const Mat4 product = t.matrix() * t.inverseMatrix();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) EXPECT_NEAR(product[col][row], row == col ? 1.f : 0.f, 1e-5f);
}

void expectPoint(const Point3& p, float x, float y, float z) {
  EXPECT_NEAR(p.x, x, 1e-6f);
  EXPECT_NEAR(p.y, y, 1e-6f);
  EXPECT_NEAR(p.z, z, 1e-6f);
}
}  // namespace

TEST(XmlTransform, EmptyTransformIsIdentity) { EXPECT_TRUE(transformOf("").isIdentity()); }

TEST(XmlTransform, TranslateThenScaleScalesTheTranslation) {
  const Transform t = transformOf(R"(<translate x="1" y="2" z="3"/><scale value="2"/>)");
  expectRowMajor(t, {2, 0, 0, 2, 0, 2, 0, 4, 0, 0, 2, 6, 0, 0, 0, 1});
  expectPoint(t.point(Point3(1, 1, 1)), 4, 6, 8);
}

TEST(XmlTransform, ScaleThenTranslateKeepsTheTranslation) {
  const Transform t = transformOf(R"(<scale x="2"/><translate value="1 0 0"/>)");
  expectRowMajor(t, {2, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

TEST(XmlTransform, ScaleForms) {
  expectRowMajor(transformOf(R"(<scale value="2, 3, 4"/>)"), {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1});
  expectRowMajor(transformOf(R"(<scale y="5"/>)"), {1, 0, 0, 0, 0, 5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  expectRowMajor(transformOf(R"(<scale value="-1"/>)"), {-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1});
}

TEST(XmlTransform, RotateThenTranslate) {
  const Transform t = transformOf(R"(<rotate z="1" angle="90"/><translate x="1"/>)");
  expectRowMajor(t, {0, -1, 0, 1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  expectPoint(t.point(Point3(1, 0, 0)), 1, 1, 0);
}

TEST(XmlTransform, TranslateThenRotateRotatesTheTranslation) {
  const Transform t = transformOf(R"(<translate x="1"/><rotate value="0 0 2" angle="90"/>)");
  expectRowMajor(t, {0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1});
  expectPoint(t.point(Point3(1, 0, 0)), 0, 2, 0);
}

TEST(XmlTransform, ThreeOperationsApplyTopToBottom) {
  const Transform t = transformOf(R"(<scale value="2"/>
<rotate z="1" angle="90"/>
<translate z="1"/>)");
  expectPoint(t.point(Point3(1, 0, 0)), 0, 2, 1);
  expectRowMajor(t, {0, -2, 0, 0, 2, 0, 0, 0, 0, 0, 2, 1, 0, 0, 0, 1});
}

TEST(XmlTransform, RotateAboutX) {
  // Right-handed: +y goes to +z under a positive angle about +x.
  const Transform t = transformOf(R"(<rotate x="1" angle="90"/>)");
  expectRowMajor(t, {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1});
}

TEST(XmlTransform, MatrixIsRowMajor) {
  const Transform t = transformOf(R"(<matrix value="-1 0 0 0 0 1 0 1 0 0 -1 6.8 0 0 0 1"/>)");
  expectRowMajor(t, {-1, 0, 0, 0, 0, 1, 0, 1, 0, 0, -1, 6.8f, 0, 0, 0, 1});
  expectPoint(t.point(Point3(0, 0, 0)), 0, 1, 6.8f);
}

TEST(XmlTransform, NineNumbersAreTheLinearPart) {
  const Transform t = transformOf(R"(<matrix value="0 -1 0 1 0 0 0 0 3"/><translate x="5"/>)");
  expectRowMajor(t, {0, -1, 0, 5, 1, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1});
}

TEST(XmlTransform, LookAtBuildsMitsubasCameraFrame) {
  // dir = (0,0,-1); left = up x dir = (-1,0,0); up' = dir x left = (0,1,0); origin in column 4.
  const Transform t = transformOf(R"(<lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/>)");
  expectRowMajor(t, {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 5, 0, 0, 0, 1});
}

TEST(XmlTransform, LookAtWithoutUpUsesWorldYMadePerpendicular) {
  const Transform t = transformOf(R"(<lookat origin="0, 0, 5" target="0, 0, 0"/>)");
  expectRowMajor(t, {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 5, 0, 0, 0, 1});
  // Looking straight down -Y: up falls back to +Z; left = z x (-y) = (1,0,0), up' = (0,0,1).
  const Transform down = transformOf(R"(<lookat origin="0, 5, 0" target="0, 0, 0"/>)");
  expectRowMajor(down, {1, 0, 0, 0, 0, 0, -1, 5, 0, 1, 0, 0, 0, 0, 0, 1});
}

TEST(XmlTransform, LookAtThenTranslate) {
  const Transform t = transformOf(R"(<lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/>
<translate x="1" y="2"/>)");
  expectRowMajor(t, {-1, 0, 0, 1, 0, 1, 0, 2, 0, 0, -1, 5, 0, 0, 0, 1});
}
