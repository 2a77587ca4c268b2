// <include>: paths relative to the including file, children spliced in, shared ids and
// parameters, cycles and missing files. Also parseSceneFile() on real files.
#include "xml_test_util.h"

using namespace lp;
using lptest::TempDir;

TEST(XmlInclude, ChildrenAreSplicedInPlaceAndIdsAreShared) {
  TempDir dir;
  dir.write("parts/materials.xml", R"(<scene version="0.6.0">
  <default name="albedo" value="0.5"/>
  <bsdf type="diffuse" id="grey"><float name="albedo" value="$albedo"/></bsdf>
  <include filename="lights/lamp.xml"/>
</scene>)");
  dir.write("parts/lights/lamp.xml", R"(<scene version="0.5.0">
  <emitter type="point"/>
</scene>)");
  const std::string main = dir.write("main.xml", R"(<scene version="0.6.0">
  <integrator type="path"/>
  <include filename="parts/materials.xml"/>
  <shape type="cube"><ref id="grey"/></shape>
</scene>)");
  const auto root = parseSceneFile(main);
  ASSERT_EQ(root->children.size(), 4u);
  EXPECT_EQ(root->children[0].node->type, "path");
  EXPECT_EQ(root->children[1].node->type, "diffuse");
  EXPECT_EQ(root->children[2].node->type, "point");
  EXPECT_EQ(root->children[3].node->children.at(0).node, root->children[1].node);
  EXPECT_FLOAT_EQ(root->children[1].node->props.getFloat("albedo"), 0.5f);
  // Locations name the file each tag stands in.
  EXPECT_EQ(root->location.str(), main + ":1:1");
  EXPECT_EQ(root->children[1].node->location.str(), dir.path("parts/materials.xml") + ":3:3");
  EXPECT_EQ(root->children[2].node->location.str(), dir.path("parts/lights/lamp.xml") + ":2:3");
}

TEST(XmlInclude, DefinesReachIncludedFiles) {
  TempDir dir;
  dir.write("inc.xml", R"(<scene version="0.6.0"><default name="t" value="bdpt"/><integrator type="$t"/></scene>)");
  const std::string main = dir.write("main.xml", R"(<scene version="0.6.0"><include filename="inc.xml"/></scene>)");
  EXPECT_EQ(parseSceneFile(main)->children.at(0).node->type, "bdpt");
  EXPECT_EQ(parseSceneFile(main, {{"t", "path"}})->children.at(0).node->type, "path");
}

TEST(XmlInclude, ParseSceneStringResolvesIncludesAgainstItsPath) {
  TempDir dir;
  dir.write("sub/inc.xml", R"(<scene version="0.6.0"><sampler type="independent"/></scene>)");
  const auto root = parseSceneString(R"(<scene version="0.6.0"><include filename="sub/inc.xml"/></scene>)",
                                     dir.path("virtual.xml"));
  EXPECT_EQ(root->children.at(0).node->type, "independent");
}

TEST(XmlInclude, DuplicateIdAcrossFilesIsAnError) {
  TempDir dir;
  dir.write("inc.xml", "<scene version=\"0.6.0\">\n<bsdf type=\"diffuse\" id=\"a\"/></scene>");
  const std::string main =
      dir.write("main.xml", "<scene version=\"0.6.0\"><bsdf type=\"diffuse\" id=\"a\"/>\n<include filename=\"inc.xml\"/></scene>");
  EXPECT_LOAD_ERROR(parseSceneFile(main), dir.path("inc.xml") + ":2:22", "duplicate id \"a\" (first used at " + main + ":1:45)");
}

TEST(XmlInclude, CyclesAreAnError) {
  TempDir dir;
  dir.write("a.xml", "<scene version=\"0.6.0\">\n  <include filename=\"b.xml\"/>\n</scene>");
  dir.write("b.xml", "<scene version=\"0.6.0\">\n<include filename=\"./a.xml\"/>\n</scene>");
  EXPECT_LOAD_ERROR(parseSceneFile(dir.path("a.xml")), dir.path("b.xml") + ":2:10", "include cycle");
  dir.write("self.xml", "<scene version=\"0.6.0\"><include filename=\"self.xml\"/></scene>");
  EXPECT_LOAD_ERROR(parseSceneFile(dir.path("self.xml")), dir.path("self.xml") + ":1:33", "include cycle");
}

TEST(XmlInclude, MissingIncludedFileIsNamedAtTheIncludeTag) {
  TempDir dir;
  const std::string main = dir.write("main.xml", "<scene version=\"0.6.0\">\n\n   <include filename=\"gone.xml\"/></scene>");
  EXPECT_LOAD_ERROR(parseSceneFile(main), main + ":3:13", "scene file \"" + dir.path("gone.xml") + "\" does not exist");
}

TEST(XmlInclude, ErrorsInsideIncludedFilesPointIntoThem) {
  TempDir dir;
  dir.write("inc.xml", "<scene version=\"0.6.0\">\n\n<float name=\"x\" value=\"one\"/></scene>");
  dir.write("old.xml", "<scene version=\"0.3.0\"/>");
  const std::string main = dir.write("main.xml", "<scene version=\"0.6.0\"><include filename=\"inc.xml\"/></scene>");
  EXPECT_LOAD_ERROR(parseSceneFile(main), dir.path("inc.xml") + ":3:17", "is not a finite number");
  const std::string old = dir.write("main2.xml", "<scene version=\"0.6.0\"><include filename=\"old.xml\"/></scene>");
  EXPECT_LOAD_ERROR(parseSceneFile(old), dir.path("old.xml") + ":1:8", "\"0.3.0\" is not supported");
  EXPECT_LOAD_ERROR(parseSceneString("<scene version=\"0.6.0\"><shape type=\"cube\"><include filename=\"inc.xml\"/></shape></scene>",
                                     dir.path("x.xml")),
                    dir.path("x.xml") + ":1:43", "<include> may only appear directly inside <scene>");
}

TEST(XmlInclude, ADirectoryIsNotAScene) {
  TempDir dir;
  EXPECT_LOAD_ERROR(parseSceneFile(dir.path("")), "", "is a directory");
}
