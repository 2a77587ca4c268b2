// Helpers for the texture tests: a scratch folder, textures built through the registry, and
// interactions at a given uv.
#pragma once
#include "common/scratch.h"
#include "core/image/image.h"
#include "core/plugin/plugin.h"
#include "core/texture/texture.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <unistd.h>
#include <string>

namespace lptest {

// A fresh folder per test process, removed again when the process exits.
inline std::string scratchDir() { return lptest::processScratchDir("texture"); }

inline std::shared_ptr<const lp::Texture> makeTexture(const std::string& name, const lp::Properties& props) {
  auto obj = lp::PluginRegistry::instance().create(lp::ObjectKind::Texture, name, props);
  auto tex = std::dynamic_pointer_cast<const lp::Texture>(obj);
  if (!tex) throw std::runtime_error(name + " did not create a texture");
  return tex;
}

inline lp::SurfaceInteraction at(float u, float v) {
  lp::SurfaceInteraction si;
  si.uv = lp::Point2(u, v);
  return si;
}

// Where the tests pretend the filename parameter stands in a scene file.
inline lp::SourceLocation sceneLocation() { return lp::SourceLocation{"/nowhere/scene.xml", 12, 7}; }

void writeTestJPEG(const std::string& path, int width, int height, size_t keepBytes);

}  // namespace lptest
