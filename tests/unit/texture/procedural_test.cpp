// checkerboard and scale.
#include "texture_helpers.h"

using namespace lp;
using namespace lptest;

namespace {

TEST(Checkerboard, MitsubaDefaultsAndCells) {
  auto tex = makeTexture("checkerboard", Properties("checkerboard"));
  // 2 x 2 cells per unit square; equal cell parities give color0 (0.4), others color1 (0.2).
  EXPECT_FLOAT_EQ(tex->eval(at(0.1f, 0.1f)).x, 0.4f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.6f, 0.1f)).x, 0.2f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.1f, 0.6f)).x, 0.2f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.6f, 0.6f)).x, 0.4f);
  EXPECT_FLOAT_EQ(tex->eval(at(1.1f, 0.1f)).x, 0.4f);
  EXPECT_FLOAT_EQ(tex->eval(at(1.6f, 1.1f)).x, 0.2f);
  EXPECT_FLOAT_EQ(tex->mean().y, 0.3f);
  EXPECT_FLOAT_EQ(tex->maximum(), 0.4f);
}

TEST(Checkerboard, NegativeCoordinatesTruncateTowardsZero) {
  auto tex = makeTexture("checkerboard", Properties("checkerboard"));
  // (int)(-0.2 * 2) = 0: the cell at the origin extends to u = -0.5.
  EXPECT_FLOAT_EQ(tex->eval(at(-0.2f, 0.1f)).x, 0.4f);
  // (int)(-0.7 * 2) = -1: odd.
  EXPECT_FLOAT_EQ(tex->eval(at(-0.7f, 0.1f)).x, 0.2f);
}

TEST(Checkerboard, ColoursAndUvTransform) {
  Properties p("checkerboard");
  p.setColor("color0", Spectrum(0.8f, 0.7f, 0.6f));
  p.setColor("color1", Spectrum(0.1f, 0.2f, 0.3f));
  p.setFloat("uscale", 20.f);
  p.setFloat("vscale", 80.f);
  p.setFloat("uoffset", 0.01f);
  auto tex = makeTexture("checkerboard", p);
  // u' = 0.03 * 20 + 0.01 = 0.61 (cell 1), v' = 0.001 * 80 = 0.08 (cell 0): color1.
  EXPECT_FLOAT_EQ(tex->eval(at(0.03f, 0.001f)).z, 0.3f);
  // u' = 0.01 (cell 0), v' = 0.08 (cell 0): color0.
  EXPECT_FLOAT_EQ(tex->eval(at(0.f, 0.001f)).x, 0.8f);
}

TEST(Scale, FloatAndSpectrumFactors) {
  Properties inner("checkerboard");
  Properties p("scale");
  p.addChild(std::const_pointer_cast<Texture>(makeTexture("checkerboard", inner)));
  p.setFloat("scale", 2.5f);
  auto tex = makeTexture("scale", p);
  EXPECT_FLOAT_EQ(tex->eval(at(0.1f, 0.1f)).x, 1.f);
  EXPECT_FLOAT_EQ(tex->eval(at(0.6f, 0.1f)).y, 0.5f);
  EXPECT_FLOAT_EQ(tex->mean().z, 0.75f);
  EXPECT_FLOAT_EQ(tex->evalFloat(at(0.6f, 0.1f)), 0.5f);

  Properties q("scale");
  q.setColor("value", Spectrum(0.5f));
  q.setColor("scale", Spectrum(1.f, 2.f, 4.f));
  auto coloured = makeTexture("scale", q);
  EXPECT_TRUE(coloured->isConstant());
  EXPECT_FLOAT_EQ(coloured->eval(at(0.f, 0.f)).z, 2.f);
  EXPECT_FLOAT_EQ(coloured->maximum(), 2.f);
}

TEST(Scale, NeedsSomethingToScale) {
  Properties p("scale");
  p.setFloat("scale", 2.f);
  EXPECT_THROW(makeTexture("scale", p), LoadError);
}

}  // namespace
