// <spectrum> and <blackbody>, and the colour helpers behind them (core/xml/color.h).
#include "core/xml/color.h"
#include "xml_test_util.h"

using namespace lp;
using lptest::parseSnippet;

namespace {
Spectrum colorOf(const std::string& tag) {
  const auto root = parseSnippet("<emitter type=\"area\">" + tag + "</emitter>");
  return root->children.at(0).node->props.getColor("c");
}
}  // namespace

// CIE 1931 2-degree table values (CIE 015:2004); the fit of Wyman et al. 2013 stays within 0.01
// of them at these wavelengths.
TEST(XmlColor, MatchingFunctionFitFollowsTheCieTable) {
  struct Row {
    double w, x, y, z;
  };
  for (const Row& r : {Row{450, 0.3362, 0.0380, 1.7721}, Row{555, 0.5121, 1.0000, 0.0057},
                       Row{600, 1.0622, 0.6310, 0.0008}, Row{650, 0.2835, 0.1070, 0.0000}}) {
    const Vec3d c = xml::cieXyzMatching(r.w);
    EXPECT_NEAR(c.x, r.x, 0.01) << r.w;
    EXPECT_NEAR(c.y, r.y, 0.01) << r.w;
    EXPECT_NEAR(c.z, r.z, 0.01) << r.w;
  }
}

TEST(XmlColor, SpectrumWithOneNumberIsGrey) {
  const Spectrum c = colorOf(R"(<spectrum name="c" value="0.35"/>)");
  EXPECT_FLOAT_EQ(c.x, 0.35f);
  EXPECT_FLOAT_EQ(c.y, 0.35f);
  EXPECT_FLOAT_EQ(c.z, 0.35f);
}

TEST(XmlColor, ConstantSpectrumPairsGiveExactGrey) {
  const Spectrum c = colorOf(R"(<spectrum name="c" value="400:0.6, 550:0.6, 700:0.6"/>)");
  EXPECT_NEAR(c.x, 0.6f, 1e-5f);
  EXPECT_NEAR(c.y, 0.6f, 1e-5f);
  EXPECT_NEAR(c.z, 0.6f, 1e-5f);
}

// Reference computed independently (Python, same fit and matrix, 1 nm sums over 360-830 nm).
TEST(XmlColor, RisingSpectrumMatchesReference) {
  const Spectrum c = colorOf(R"(<spectrum name="c" value="500:0.2, 600:0.8"/>)");
  EXPECT_NEAR(c.x, 0.8995770f, 1e-5f);
  EXPECT_NEAR(c.y, 0.4513054f, 1e-5f);
  EXPECT_NEAR(c.z, 0.1523997f, 1e-5f);
}

TEST(XmlColor, NarrowBandsLandInTheirChannel) {
  const Spectrum red = xml::spectrumToLinearRgb({{619, 0}, {620, 1}, {650, 1}, {651, 0}});
  const Spectrum green = xml::spectrumToLinearRgb({{519, 0}, {520, 1}, {550, 1}, {551, 0}});
  const Spectrum blue = xml::spectrumToLinearRgb({{439, 0}, {440, 1}, {470, 1}, {471, 0}});
  EXPECT_GT(red.x, 5 * std::max(red.y, red.z));
  EXPECT_GT(green.y, 2 * std::max(green.x, green.z));
  EXPECT_GT(blue.z, 5 * std::max(blue.x, blue.y));
}

TEST(XmlColor, SpectrumIsLinearInItsValues) {
  const Spectrum a = xml::spectrumToLinearRgb({{450, 0.1}, {520, 0.9}, {610, 0.3}});
  const Spectrum b = xml::spectrumToLinearRgb({{450, 0.3}, {520, 2.7}, {610, 0.9}});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], 3 * a[i], 1e-5f);
}

TEST(XmlColor, PlanckRadianceMatchesReference) {
  // 2 h c^2 / l^5 / (exp(h c / (l k T)) - 1), evaluated in Python with CODATA 2018 constants.
  EXPECT_NEAR(xml::planckRadiance(500, 5000), 12107.19059, 1e-3);
  EXPECT_NEAR(xml::planckRadiance(1000, 3000), 992.403333, 1e-5);
}

TEST(XmlColor, BlackbodyColourFollowsTemperatureAndScale) {
  const Spectrum warm = colorOf(R"(<blackbody name="c" temperature="2000K"/>)");
  EXPECT_NEAR(warm.x, 13.147715f, 1e-3f);
  EXPECT_NEAR(warm.y, 4.424220f, 1e-3f);
  EXPECT_NEAR(warm.z, 0.1330851f, 1e-4f);
  const Spectrum hot = colorOf(R"(<blackbody name="c" temperature="20000" scale="1e-6"/>)");
  EXPECT_NEAR(hot.x, 0.5356677f, 1e-5f);
  EXPECT_NEAR(hot.y, 0.8914278f, 1e-5f);
  EXPECT_NEAR(hot.z, 1.7395465f, 1e-5f);
}

TEST(XmlColor, SrgbTransferFunction) {
  EXPECT_DOUBLE_EQ(xml::srgbToLinear(0.0), 0.0);
  EXPECT_DOUBLE_EQ(xml::srgbToLinear(1.0), 1.0);
  EXPECT_DOUBLE_EQ(xml::srgbToLinear(0.04045), 0.04045 / 12.92);
  EXPECT_NEAR(xml::srgbToLinear(0.5), 0.2140411405, 1e-9);
}
