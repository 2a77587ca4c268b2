// Object tags, ids, refs, defaults, $-substitution and pluginsNamed().
#include "xml_test_util.h"

using namespace lp;
using lptest::childNode;
using lptest::parseSnippet;

TEST(XmlStructure, RootSceneNodeHasKindAndLocation) {
  const auto root = parseSceneString("<?xml version=\"1.0\"?>\n  <scene version=\"0.6.0\"/>", "a.xml");
  EXPECT_EQ(root->tag, "scene");
  EXPECT_EQ(root->kind, ObjectKind::Scene);
  EXPECT_EQ(root->type, "");
  EXPECT_EQ(root->location.str(), "a.xml:2:3");
  EXPECT_TRUE(root->children.empty());
}

TEST(XmlStructure, EveryObjectTagMapsToItsKind) {
  const auto root = parseSnippet(R"(<integrator type="path"/>
<sensor type="perspective"/>
<film type="hdrfilm"/>
<rfilter type="box"/>
<sampler type="independent"/>
<shape type="obj"/>
<bsdf type="diffuse"/>
<texture type="bitmap"/>
<emitter type="area"/>)");
  const ObjectKind expected[] = {ObjectKind::Integrator, ObjectKind::Sensor, ObjectKind::Film,
                                 ObjectKind::RFilter,    ObjectKind::Sampler, ObjectKind::Shape,
                                 ObjectKind::BSDF,       ObjectKind::Texture, ObjectKind::Emitter};
  const char* types[] = {"path", "perspective", "hdrfilm", "box", "independent", "obj", "diffuse", "bitmap", "area"};
  ASSERT_EQ(root->children.size(), 9u);
  for (size_t i = 0; i < 9; ++i) {
    const XmlNode& n = childNode(*root, i);
    EXPECT_EQ(n.kind, expected[i]) << i;
    EXPECT_EQ(n.type, types[i]);
    EXPECT_EQ(n.tag, kindName(expected[i]));
    EXPECT_EQ(n.props.pluginType(), types[i]);
    EXPECT_EQ(n.location.str(), "mem.xml:" + std::to_string(i + 2) + ":1");
    EXPECT_EQ(n.props.location().str(), n.location.str());
    EXPECT_EQ(root->children[i].location.str(), n.location.str());
  }
}

TEST(XmlStructure, NestedObjectsBecomeNamedChildrenInFileOrder) {
  const auto root = parseSnippet(R"(<shape type="sphere" id="ball">
  <float name="radius" value="2"/>
  <bsdf type="twosided" name="outer">
    <bsdf type="diffuse"><texture type="checkerboard" name="reflectance"/></bsdf>
  </bsdf>
  <emitter type="area"/>
</shape>)");
  ASSERT_EQ(root->children.size(), 1u);
  const XmlNode& shape = childNode(*root, 0);
  EXPECT_EQ(shape.id, "ball");
  EXPECT_EQ(shape.props.id(), "ball");
  EXPECT_FLOAT_EQ(shape.props.getFloat("radius"), 2.f);
  ASSERT_EQ(shape.children.size(), 2u);
  EXPECT_EQ(shape.children[0].name, "outer");
  EXPECT_EQ(shape.children[1].name, "");
  EXPECT_EQ(shape.children[1].node->kind, ObjectKind::Emitter);
  const XmlNode& inner = childNode(childNode(shape, 0), 0);
  EXPECT_EQ(inner.type, "diffuse");
  ASSERT_EQ(inner.children.size(), 1u);
  EXPECT_EQ(inner.children[0].name, "reflectance");
  EXPECT_EQ(inner.children[0].node->type, "checkerboard");
  EXPECT_EQ(inner.children[0].location.str(), "mem.xml:5:26");
}

TEST(XmlStructure, RefsShareTheReferencedNode) {
  const auto root = parseSnippet(R"(<bsdf type="diffuse" id="white"/>
<shape type="cube">
  <ref id="white"/>
</shape>
<shape type="sphere">
  <ref name="bsdf" id="white"/>
</shape>)");
  ASSERT_EQ(root->children.size(), 3u);
  const XmlNodePtr white = root->children[0].node;
  const XmlChild& first = root->children[1].node->children.at(0);
  const XmlChild& second = root->children[2].node->children.at(0);
  EXPECT_EQ(first.node, white);
  EXPECT_EQ(first.name, "");
  EXPECT_EQ(first.location.str(), "mem.xml:4:3");
  EXPECT_EQ(second.node, white);
  EXPECT_EQ(second.name, "bsdf");
}

TEST(XmlStructure, AliasGivesASecondId) {
  const auto root = parseSnippet(R"(<bsdf type="diffuse" id="a"/>
<alias id="a" as="b"/>
<shape type="cube"><ref id="b"/></shape>)");
  EXPECT_EQ(root->children.at(1).node->children.at(0).node, root->children.at(0).node);
}

TEST(XmlStructure, DefaultsSubstituteIntoEveryAttribute) {
  const auto root = parseSnippet(R"(<default name="integrator" value="bdpt"/>
<default name="spp" value="16"/>
<default name="tag" value="walls"/>
<integrator type="$integrator" id="$tag-$spp">
  <integer name="maxDepth" value="$spp"/>
  <string name="$tag" value="cost $ 5 and $spp$spp"/>
</integrator>)");
  const XmlNode& integrator = childNode(*root, 0);
  EXPECT_EQ(integrator.type, "bdpt");
  EXPECT_EQ(integrator.id, "walls-16");
  EXPECT_EQ(integrator.props.getInt("maxDepth"), 16);
  EXPECT_EQ(integrator.props.getString("walls"), "cost $ 5 and 1616");
}

TEST(XmlStructure, DefinesOverrideDefaults) {
  const Defines defines{{"integrator", "path"}, {"spp", "64"}, {"unused", "x"}};
  const auto root = parseSnippet(R"(<default name="integrator" value="bdpt"/>
<default name="spp" value="16"/>
<default name="maxDepth" value="5"/>
<integrator type="$integrator">
  <integer name="sampleCount" value="$spp"/>
  <integer name="maxDepth" value="$maxDepth"/>
</integrator>)",
                                 defines);
  const XmlNode& integrator = childNode(*root, 0);
  EXPECT_EQ(integrator.type, "path");
  EXPECT_EQ(integrator.props.getInt("sampleCount"), 64);
  EXPECT_EQ(integrator.props.getInt("maxDepth"), 5);
}

TEST(XmlStructure, DefaultsMayFollowTheirUseAndTheFirstOneWins) {
  const auto root = parseSnippet(R"(<integrator type="$name"/>
<default name="name" value="path"/>
<default name="name" value="bdpt"/>)");
  EXPECT_EQ(childNode(*root, 0).type, "path");
}

TEST(XmlStructure, ValueTagsDirectlyInsideSceneGoToItsProperties) {
  const auto root = parseSnippet(R"(<float name="scale" value="0.5"/>)");
  EXPECT_FLOAT_EQ(root->props.getFloat("scale"), 0.5f);
  EXPECT_EQ(root->props.location("scale").str(), "mem.xml:2:1");
}

TEST(XmlStructure, Version05AndVariantsOf06AreAccepted) {
  for (const char* v : {"0.5.0", "0.5.1", "0.6.0", "0.6.9", "0.6"}) {
    const auto root = parseSceneString("<scene version=\"" + std::string(v) + "\"/>", "v.xml");
    EXPECT_EQ(root->kind, ObjectKind::Scene) << v;
  }
}

TEST(XmlStructure, PluginsNamedListsEachPairOnceInFileOrder) {
  const auto root = parseSnippet(R"(<integrator type="path"/>
<bsdf type="twosided" id="w"><bsdf type="diffuse"/></bsdf>
<shape type="rectangle"><ref id="w"/></shape>
<shape type="rectangle"><bsdf type="diffuse"/></shape>
<texture type="diffuse"/>
<shape type="cube"><ref id="w"/><emitter type="area"/></shape>)");
  const std::vector<std::pair<ObjectKind, std::string>> expected{
      {ObjectKind::Integrator, "path"},    {ObjectKind::BSDF, "twosided"}, {ObjectKind::BSDF, "diffuse"},
      {ObjectKind::Shape, "rectangle"},    {ObjectKind::Texture, "diffuse"}, {ObjectKind::Shape, "cube"},
      {ObjectKind::Emitter, "area"}};
  EXPECT_EQ(pluginsNamed(*root), expected);
}

TEST(XmlStructure, LocationsSurviveByteOrderMarksAndCrLf) {
  const std::string text = "\xEF\xBB\xBF<scene version=\"0.6.0\">\r\n  <shape type=\"cube\"/>\r\n  <float name=\"x\" value=\"?\"/>\r\n</scene>";
  const std::string message = lptest::loadErrorOf([&] { parseSceneString(text, "bom.xml"); });
  EXPECT_EQ(message.rfind("bom.xml:3:19: error:", 0), 0u) << message;
  const auto root = parseSceneString(text.substr(0, text.find("  <float")) + "</scene>", "bom.xml");
  EXPECT_EQ(root->children.at(0).node->location.str(), "bom.xml:2:3");
}
