// The plugin loader: plugins are loaded by name on first use, only those a scene names; a
// plugin built for another ABI is refused with a clear message; unknown names list the
// available ones.
#include "common/paths.h"
#include "core/plugin/plugin.h"
#include "core/scene/builder.h"
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>

namespace {

std::vector<std::string> loadedNames() {
  std::vector<std::string> names;
  for (const auto& p : lp::PluginRegistry::instance().loadedLibraries())
    names.push_back(std::filesystem::path(p).stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs first in this process (gtest keeps file order): nothing has been loaded before.
TEST(PluginLoader, LoadsOnlyThePluginsTheSceneNames) {
  EXPECT_TRUE(loadedNames().empty());
  auto scene = lp::loadScene(lptest::sourceDir() + "/scenes/cornell-box/scene.xml", {{"integrator", "path"}});
  ASSERT_TRUE(scene);
  EXPECT_EQ(loadedNames(), (std::vector<std::string>{"diffuse", "path"}));
}

TEST(PluginLoader, UnknownNameListsTheAvailablePlugins) {
  lp::Properties p("nosuchbsdf");
  try {
    lp::PluginRegistry::instance().create(lp::ObjectKind::BSDF, "nosuchbsdf", p);
    FAIL() << "expected a LoadError";
  } catch (const lp::LoadError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown bsdf plugin \"nosuchbsdf\""), std::string::npos) << msg;
    EXPECT_NE(msg.find("diffuse"), std::string::npos) << msg;
    EXPECT_NE(msg.find("twosided"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("path,"), std::string::npos) << "integrators are not BSDFs: " << msg;
  }
}

TEST(PluginLoader, RefusesAPluginBuiltForAnotherAbi) {
  setenv("LIGHTPATH_PLUGIN_PATH", LIGHTPATH_TEST_PLUGIN_DIR, 1);
  lp::Properties p("staleabi");
  try {
    lp::PluginRegistry::instance().create(lp::ObjectKind::BSDF, "staleabi", p);
    FAIL() << "expected a LoadError";
  } catch (const lp::LoadError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ABI"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rebuild"), std::string::npos) << msg;
  }
  unsetenv("LIGHTPATH_PLUGIN_PATH");
}

TEST(PluginLoader, KindMismatchIsAnError) {
  // "path" is an integrator; asking for it as a BSDF must not hand out an integrator.
  lp::Properties p("path");
  EXPECT_THROW(lp::PluginRegistry::instance().create(lp::ObjectKind::BSDF, "path", p), lp::LoadError);
}

TEST(PluginLoader, BuiltinsAreRegistered) {
  auto& r = lp::PluginRegistry::instance();
  for (const char* s : {"rectangle", "cube", "sphere", "disk", "obj", "ply", "serialized"})
    EXPECT_TRUE(r.exists(lp::ObjectKind::Shape, s)) << s;
  for (const char* e : {"area", "point"}) EXPECT_TRUE(r.exists(lp::ObjectKind::Emitter, e)) << e;
  for (const char* f : {"box", "tent", "gaussian"}) EXPECT_TRUE(r.exists(lp::ObjectKind::RFilter, f)) << f;
  for (const char* s : {"independent", "sobol"}) EXPECT_TRUE(r.exists(lp::ObjectKind::Sampler, s)) << s;
  EXPECT_TRUE(r.exists(lp::ObjectKind::Sensor, "perspective"));
  EXPECT_TRUE(r.exists(lp::ObjectKind::Film, "hdrfilm"));
  EXPECT_TRUE(r.exists(lp::ObjectKind::Film, "ldrfilm"));
}

}  // namespace
