// The project's benchmark scenes in ../shared parse without error, and the Cornell box names
// exactly the plugins it should.
#include "common/paths.h"
#include "xml_test_util.h"

using namespace lp;

TEST(XmlSharedScenes, EverySceneAndBenchFileParses) {
  LP_REQUIRE_SHARED();
  int parsed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(lptest::sharedDir() + "/scenes")) {
    for (const char* name : {"scene.xml", "bench.xml", "bench-arealight.xml"}) {
      const auto path = entry.path() / name;
      if (!std::filesystem::exists(path)) continue;
      SCOPED_TRACE(path.string());
      XmlNodePtr root;
      EXPECT_NO_THROW(root = parseSceneFile(path.string())) << lptest::loadErrorOf([&] { parseSceneFile(path.string()); });
      if (!root) continue;
      EXPECT_FALSE(root->children.empty());
      EXPECT_FALSE(pluginsNamed(*root).empty());
      ++parsed;
    }
  }
  // Six scene folders with scene.xml and bench.xml each, plus dining-room/bench-arealight.xml.
  EXPECT_EQ(parsed, 13);
}

TEST(XmlSharedScenes, CornellBoxBenchNamesExactlyItsPlugins) {
  LP_REQUIRE_SHARED();
  const auto root = parseSceneFile(lptest::sharedDir() + "/scenes/cornell-box/bench.xml", {{"integrator", "path"}});
  const std::vector<std::pair<ObjectKind, std::string>> expected{
      {ObjectKind::Integrator, "path"}, {ObjectKind::Sensor, "perspective"}, {ObjectKind::Sampler, "independent"},
      {ObjectKind::Film, "hdrfilm"},    {ObjectKind::RFilter, "box"},        {ObjectKind::BSDF, "twosided"},
      {ObjectKind::BSDF, "diffuse"},    {ObjectKind::Shape, "rectangle"},    {ObjectKind::Shape, "cube"},
      {ObjectKind::Emitter, "area"}};
  EXPECT_EQ(pluginsNamed(*root), expected);
  // Defaults and the -D value reached their attributes.
  const XmlNode& integrator = *root->children.at(0).node;
  EXPECT_EQ(integrator.props.getInt("maxDepth"), 65);
  const XmlNode& sensor = *root->children.at(1).node;
  EXPECT_FLOAT_EQ(sensor.props.getFloat("fov"), 19.5f);
  EXPECT_FLOAT_EQ(sensor.props.getTransform("toWorld").matrix()[3][2], 6.8f);
  const XmlNode& film = *sensor.children.at(1).node;
  EXPECT_EQ(film.props.getInt("width"), 256);
  // Eight bsdfs, then eight shapes that refer to them; the light carries an area emitter.
  ASSERT_EQ(root->children.size(), 18u);
  const XmlNode& light = *root->children.back().node;
  ASSERT_EQ(light.children.size(), 2u);
  EXPECT_EQ(light.children[0].node, root->children.at(9).node);
  EXPECT_EQ(light.children[0].node->id, "Light");
  const Spectrum radiance = light.children[1].node->props.getColor("radiance");
  EXPECT_FLOAT_EQ(radiance.x, 17.f);
  EXPECT_FLOAT_EQ(radiance.z, 4.f);
}
