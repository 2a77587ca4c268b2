// Value tags: integer, float, boolean, string, rgb, srgb, point, vector (colour spectra and
// transforms have their own files).
#include "xml_test_util.h"

using namespace lp;
using lptest::parseSnippet;

namespace {
const Properties& propsOf(const std::string& valueTags) {
  static XmlNodePtr keep;
  keep = parseSnippet("<bsdf type=\"diffuse\">\n" + valueTags + "\n</bsdf>");
  return keep->children.at(0).node->props;
}
void expectVec(const Vec3& v, float x, float y, float z) {
  EXPECT_FLOAT_EQ(v.x, x);
  EXPECT_FLOAT_EQ(v.y, y);
  EXPECT_FLOAT_EQ(v.z, z);
}
}  // namespace

TEST(XmlValues, Integers) {
  const Properties& p = propsOf(R"(<integer name="a" value="42"/>
<integer name="b" value="-7"/>
<integer name="c" value=" +3 "/>
<integer name="d" value="9000000000"/>)");
  EXPECT_EQ(p.type("a"), PropertyType::Integer);
  EXPECT_EQ(p.getInt("a"), 42);
  EXPECT_EQ(p.getInt("b"), -7);
  EXPECT_EQ(p.getInt("c"), 3);
  EXPECT_EQ(p.getInt("d"), 9000000000LL);
}

TEST(XmlValues, Floats) {
  const Properties& p = propsOf(R"(<float name="a" value="1.5"/>
<float name="b" value="-2e-3"/>
<float name="c" value="7"/>
<float name="d" value=".25"/>)");
  EXPECT_EQ(p.type("a"), PropertyType::Float);
  EXPECT_FLOAT_EQ(p.getFloat("a"), 1.5f);
  EXPECT_FLOAT_EQ(p.getFloat("b"), -0.002f);
  EXPECT_FLOAT_EQ(p.getFloat("c"), 7.f);
  EXPECT_FLOAT_EQ(p.getFloat("d"), 0.25f);
}

TEST(XmlValues, BooleansAndStrings) {
  const Properties& p = propsOf(R"(<boolean name="t" value="true"/>
<boolean name="f" value="false"/>
<string name="s" value="textures/wood 1.png"/>
<string name="empty" value=""/>)");
  EXPECT_EQ(p.type("t"), PropertyType::Bool);
  EXPECT_TRUE(p.getBool("t"));
  EXPECT_FALSE(p.getBool("f", true));
  EXPECT_EQ(p.getString("s"), "textures/wood 1.png");
  EXPECT_EQ(p.getString("empty", "x"), "");
}

TEST(XmlValues, ValueTagsCarryTheirOwnLocation) {
  const Properties& p = propsOf("<float name=\"a\" value=\"1\"/>\n   <integer name=\"b\" value=\"2\"/>");
  // Line 2 is <bsdf>, line 3 the float, line 4 the integer indented by three blanks.
  EXPECT_EQ(p.location("a").str(), "mem.xml:3:1");
  EXPECT_EQ(p.location("b").str(), "mem.xml:4:4");
}

TEST(XmlValues, RgbTakesCommasBlanksOrOneGreyValue) {
  const Properties& p = propsOf(R"(<rgb name="a" value="0.1, 0.2, 0.3"/>
<rgb name="b" value="0.4 0.5   0.6"/>
<rgb name="c" value="0.25"/>
<rgb name="d" value="1,2 ,3" intent="reflectance"/>)");
  EXPECT_EQ(p.type("a"), PropertyType::Color);
  expectVec(p.getColor("a"), 0.1f, 0.2f, 0.3f);
  expectVec(p.getColor("b"), 0.4f, 0.5f, 0.6f);
  expectVec(p.getColor("c"), 0.25f, 0.25f, 0.25f);
  expectVec(p.getColor("d"), 1.f, 2.f, 3.f);
}

TEST(XmlValues, HexColoursAreSrgbDecoded) {
  const Properties& p = propsOf(R"(<rgb name="a" value="#ff8000"/>
<srgb name="b" value="#000a33"/>)");
  // 0x80 = 128: ((128/255 + 0.055) / 1.055)^2.4 = 0.21586050; 0x0a = 10: 10/255/12.92 = 0.0030352698;
  // 0x33 = 51: ((0.2 + 0.055) / 1.055)^2.4 = 0.033104767.
  expectVec(p.getColor("a"), 1.f, 0.21586050f, 0.f);
  expectVec(p.getColor("b"), 0.f, 0.0030352698f, 0.033104767f);
}

TEST(XmlValues, SrgbNumbersAreDecodedWithTheSrgbTransferFunction) {
  const Properties& p = propsOf(R"(<srgb name="a" value="0.5, 0.04, 1"/>
<srgb name="b" value="0.2"/>)");
  // 0.5 -> ((0.5 + 0.055) / 1.055)^2.4 = 0.21404114; 0.04 is on the linear segment: 0.04 / 12.92.
  expectVec(p.getColor("a"), 0.21404114f, 0.04f / 12.92f, 1.f);
  expectVec(p.getColor("b"), 0.033104767f, 0.033104767f, 0.033104767f);
}

TEST(XmlValues, PointsAndVectors) {
  const Properties& p = propsOf(R"(<point name="a" x="1" y="-2" z="3.5"/>
<point name="b" y="4"/>
<point name="c" value="1, 2, 3"/>
<vector name="d" x="0.88698" y="0.288862" z="0.360313"/>
<vector name="e" value="0 0 -1"/>)");
  EXPECT_EQ(p.type("a"), PropertyType::Point);
  EXPECT_EQ(p.type("d"), PropertyType::Vector);
  expectVec(p.getPoint("a"), 1.f, -2.f, 3.5f);
  expectVec(p.getPoint("b"), 0.f, 4.f, 0.f);
  expectVec(p.getPoint("c"), 1.f, 2.f, 3.f);
  expectVec(p.getVector("d"), 0.88698f, 0.288862f, 0.360313f);
  expectVec(p.getVector("e"), 0.f, 0.f, -1.f);
}

TEST(XmlValues, ASecondValueOfTheSameNameWins) {
  const Properties& p = propsOf(R"(<float name="a" value="1"/>
<float name="a" value="2"/>)");
  EXPECT_FLOAT_EQ(p.getFloat("a"), 2.f);
  EXPECT_EQ(p.location("a").str(), "mem.xml:4:1");
}
