// Every user error is a LoadError at the right file:line:col with a sentence that says what is
// wrong. Snippets start on line 2 of "mem.xml".
#include "xml_test_util.h"

using namespace lp;
using lptest::parseSnippet;

namespace {
// Puts `tag` on line 3, inside a <bsdf> on line 2, indented by two blanks.
void parseInBsdf(const std::string& tag) { parseSnippet("<bsdf type=\"diffuse\">\n  " + tag + "\n</bsdf>"); }
}  // namespace

TEST(XmlErrors, GarbageNumbersNameTagAttributeAndPosition) {
  // "  <float name="a" " is 18 characters, so value= starts in column 19.
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<float name="a" value="1.5abc"/>)"), "mem.xml:3:19",
                    "attribute value=\"1.5abc\" of <float name=\"a\"> is not a finite number");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<float name="a" value=""/>)"), "mem.xml:3:19",
                    "value=\"\" of <float name=\"a\"> is not a finite number");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<float name="a" value="nan"/>)"), "mem.xml:3:19", "is not a finite number");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<integer name="a" value="1.5"/>)"), "mem.xml:3:21",
                    "value=\"1.5\" of <integer name=\"a\"> is not an integer");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<integer name="a" value="12 monkeys"/>)"), "mem.xml:3:21", "is not an integer");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<boolean name="a" value="yes"/>)"), "mem.xml:3:21",
                    "value=\"yes\" of <boolean name=\"a\"> is not \"true\" or \"false\"");
}

TEST(XmlErrors, BadColoursAndTriples) {
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<rgb name="a" value="1, 2"/>)"), "mem.xml:3:17",
                    "value=\"1, 2\" of <rgb name=\"a\"> has 2 numbers, expected 1 or 3");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<rgb name="a" value="0.1 0.2 x"/>)"), "mem.xml:3:17", "is not a list of finite numbers");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<srgb name="a" value="0.1,,0.2"/>)"), "mem.xml:3:18", "is not a list of finite numbers");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<rgb name="a" value="#12345g"/>)"), "mem.xml:3:17", "is not a list of finite numbers");
  // "  <point name="p" x="1" " is 24 characters.
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<point name="p" x="1" y="abc"/>)"), "mem.xml:3:25",
                    "attribute y=\"abc\" of <point name=\"p\"> is not a finite number");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<vector name="v" value="1 2"/>)"), "mem.xml:3:20", "has 2 numbers, expected 3");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<spectrum name="s" value="500:x, 600:1"/>)"), "mem.xml:3:22",
                    "\"500:x\" is not a wavelength:value pair");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<spectrum name="s" value="600:1, 500:1"/>)"), "mem.xml:3:22", "strictly increasing");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<spectrum name="s" value="red"/>)"), "mem.xml:3:22",
                    "neither a number nor a list of wavelength:value pairs");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<blackbody name="s" temperature="hot"/>)"), "mem.xml:3:23",
                    "is not a positive temperature in Kelvin");
}

TEST(XmlErrors, MissingAndUnknownAttributes) {
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<float value="1"/>)"), "mem.xml:3:3", "<float> needs the attribute name=\"...\"");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<float name="a"/>)"), "mem.xml:3:3", "<float name=\"a\"> needs the attribute value");
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<float name="a" value="1" units="m"/>)"), "mem.xml:3:29",
                    "<float name=\"a\"> has no attribute \"units\" (it takes: name, value)");
  EXPECT_LOAD_ERROR(parseSnippet(R"(<shape id="x"/>)"), "mem.xml:2:1", "<shape> needs the attribute type");
  EXPECT_LOAD_ERROR(parseSnippet(R"(<shape type="cube" colour="red"/>)"), "mem.xml:2:20",
                    "<shape type=\"cube\"> has no attribute \"colour\"");
}

TEST(XmlErrors, UndefinedParameterIsReportedAtItsAttribute) {
  EXPECT_LOAD_ERROR(parseInBsdf(R"(<integer name="a" value="$spp"/>)"), "mem.xml:3:21",
                    "attribute value=\"$spp\" of <integer name=\"a\"> uses the undefined parameter $spp");
  EXPECT_LOAD_ERROR(parseSnippet(R"(<integrator type="$integrator"/>)"), "mem.xml:2:13",
                    "undefined parameter $integrator (define it with <default name=\"integrator\"");
}

TEST(XmlErrors, UnknownAndUnsupportedTags) {
  EXPECT_LOAD_ERROR(parseInBsdf("<colour name=\"a\"/>"), "mem.xml:3:3",
                    "unknown tag <colour> in <bsdf type=\"diffuse\"> (known tags: scene, integrator");
  EXPECT_LOAD_ERROR(parseSnippet("\n   <medium type=\"homogeneous\"/>"), "mem.xml:3:4", "<medium> is not supported");
  EXPECT_LOAD_ERROR(parseSnippet("<phase type=\"hg\"/>"), "mem.xml:2:1", "<phase> is not supported");
  EXPECT_LOAD_ERROR(parseSnippet("<subsurface type=\"dipole\"/>"), "mem.xml:2:1", "<subsurface> is not supported");
  EXPECT_LOAD_ERROR(parseSnippet("<scene version=\"0.6.0\"/>"), "mem.xml:2:1", "<scene> cannot be nested");
  // Stray text is reported where it stands, not at the element holding it (that used to be
  // 1:1, 2:1 and 3:3 here). "  <float name="a" value="1"/>  " is 31 characters; the CR LF
  // puts the 2 on line 4, after three blanks.
  EXPECT_LOAD_ERROR(parseSnippet("hello"), "mem.xml:2:1", "<scene> contains text \"hello\"");
  EXPECT_LOAD_ERROR(parseInBsdf("<float name=\"a\" value=\"1\"/>  &amp;"), "mem.xml:3:32", "<bsdf type=\"diffuse\"> contains text \"&\"");
  EXPECT_LOAD_ERROR(parseInBsdf("<float name=\"a\" value=\"1\">\r\n   2</float>"), "mem.xml:4:4",
                    "<float name=\"a\"> cannot contain text");
  EXPECT_LOAD_ERROR(parseInBsdf("<float name=\"a\" value=\"1\"><rgb name=\"b\" value=\"1\"/></float>"), "mem.xml:3:29",
                    "<float name=\"a\"> cannot contain <rgb>");
  EXPECT_LOAD_ERROR(parseSnippet("<shape type=\"cube\"><default name=\"a\" value=\"1\"/></shape>"), "mem.xml:2:20",
                    "<default> may only appear directly inside <scene>");
}

TEST(XmlErrors, BadTransforms) {
  const std::string open = "<shape type=\"cube\"><transform name=\"toWorld\">\n  ";
  const std::string close = "\n</transform></shape>";
  EXPECT_LOAD_ERROR(parseSnippet(open + "<shear value=\"1\"/>" + close), "mem.xml:3:3",
                    "unknown tag <shear> inside <transform> (expected translate, rotate, scale, matrix or lookat)");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<rotate x=\"1\"/>" + close), "mem.xml:3:3", "<rotate> needs the attribute angle");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<rotate angle=\"30\"/>" + close), "mem.xml:3:3", "non-zero rotation axis");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<matrix value=\"1 0 0 0 1 0 0 0 1 0 0 0 1 0 0\"/>" + close), "mem.xml:3:11",
                    "has 15 numbers, expected 16 or 9");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<matrix value=\"1 0 0 0 0 0 0 0 0 0 1 0 0 0 0 1\"/>" + close), "mem.xml:3:11",
                    "singular matrix");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<translate x=\"1\" value=\"1 2 3\"/>" + close), "mem.xml:3:20",
                    "takes either value or x, y, z, not both");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<scale z=\"0\"/>" + close), "mem.xml:3:3", "zero scale factor");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<lookat origin=\"0 0 0\" target=\"0 0 0\"/>" + close), "mem.xml:3:3",
                    "origin and target are the same point");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<lookat origin=\"0 0 0\" target=\"0 1 0\" up=\"0 2 0\"/>" + close),
                    "mem.xml:3:41", "up is zero or parallel to the view direction");
  EXPECT_LOAD_ERROR(parseSnippet(open + "<lookat origin=\"0 0\" target=\"0 1 0\"/>" + close), "mem.xml:3:11",
                    "attribute origin=\"0 0\" of <lookat> has 2 numbers, expected 3");
}

TEST(XmlErrors, DuplicateIdsAndUnknownRefs) {
  EXPECT_LOAD_ERROR(parseSnippet("<bsdf type=\"diffuse\" id=\"a\"/>\n<bsdf type=\"conductor\" id=\"a\"/>"), "mem.xml:3:24",
                    "duplicate id \"a\" (first used at mem.xml:2:22)");
  EXPECT_LOAD_ERROR(parseSnippet("<shape type=\"cube\">\n    <ref id=\"nope\"/>\n</shape>"), "mem.xml:3:10",
                    "no object with id \"nope\"");
  EXPECT_LOAD_ERROR(parseSnippet("<shape type=\"cube\"><ref name=\"bsdf\"/></shape>"), "mem.xml:2:20",
                    "<ref name=\"bsdf\"> needs the attribute id");
  // A reference to an object that comes later in the file is unknown at that point.
  EXPECT_LOAD_ERROR(parseSnippet("<shape type=\"cube\"><ref id=\"late\"/></shape>\n<bsdf type=\"diffuse\" id=\"late\"/>"),
                    "mem.xml:2:25", "no object with id \"late\"");
}

TEST(XmlErrors, UnsupportedOrMissingVersion) {
  EXPECT_LOAD_ERROR(parseSceneString("<scene version=\"2.0.0\"/>", "v.xml"), "v.xml:1:8",
                    "scene version \"2.0.0\" is not supported");
  EXPECT_LOAD_ERROR(parseSceneString("<scene version=\"0.4.0\"/>", "v.xml"), "v.xml:1:8", "\"0.4.0\" is not supported");
  EXPECT_LOAD_ERROR(parseSceneString("<scene version=\"0.6.0beta\"/>", "v.xml"), "v.xml:1:8",
                    "\"0.6.0beta\" is not supported");
  EXPECT_LOAD_ERROR(parseSceneString("\n<scene/>", "v.xml"), "v.xml:2:1", "<scene> needs a version attribute");
  EXPECT_LOAD_ERROR(parseSceneString("<shape type=\"cube\"/>", "v.xml"), "v.xml:1:1",
                    "root element of a scene file must be <scene>, not <shape>");
}

TEST(XmlErrors, MalformedXmlCarriesPugixmlDescription) {
  // pugixml stops at the mismatched closing tag on line 3.
  EXPECT_LOAD_ERROR(parseSceneString("<scene version=\"0.6.0\">\n<shape type=\"cube\">\n</bsdf>\n</scene>", "bad.xml"),
                    "bad.xml:3", "malformed XML: Start-end tags mismatch");
  EXPECT_LOAD_ERROR(parseSceneString("<scene version=\"0.6.0\">\n  <float name=\"a\" value=\"1/>\n</scene>", "bad.xml"),
                    "bad.xml", "malformed XML:");
  EXPECT_LOAD_ERROR(parseSceneString("", "empty.xml"), "empty.xml", "malformed XML: No document element found");
}

TEST(XmlErrors, MissingFileIsNamed) {
  EXPECT_LOAD_ERROR(parseSceneFile("/nonexistent/dir/scene.xml"), "",
                    "scene file \"/nonexistent/dir/scene.xml\" does not exist");
}
