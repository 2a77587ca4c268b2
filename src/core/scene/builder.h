// Turns a parsed XML tree into live objects: children first, then the object itself through
// the plugin registry; then every parameter the object never read is reported at its
// file:line (a warning, or an error under -w).
#pragma once
#include "core/scene/scene.h"
#include "core/xml/xml.h"
#include <memory>
#include <string>
#include <vector>

namespace lp {

struct BuildOptions {
  // -i NAME: replace the scene's integrator type (keeping its parameters), or add one.
  std::string integratorOverride;
};

// Applies the integrator override to the tree (before plugins are listed or loaded).
void overrideIntegrator(XmlNode& root, const std::string& type);
// Sets the boolean parameter `name` to true on the scene's integrator (a command-line switch
// such as --strategies). An integrator that does not read it gets the usual unused-parameter
// warning. Throws LoadError when the scene names no integrator.
void setIntegratorSwitch(XmlNode& root, const std::string& name);
std::shared_ptr<Scene> buildScene(const XmlNodePtr& root, const BuildOptions& options = {});
// Creates a single object from a node (and its children); for tests and tools.
ObjectPtr buildObject(const XmlNodePtr& node);

// Every plugin the tree names that cannot be found, once each, at its first file:line, with
// the names that are available: so a user sees all that is missing at once.
std::vector<LoadError> missingPlugins(const XmlNode& root);

// Loads a scene file completely: parse, override, build. A scene without an integrator gets
// `path` with maxDepth 2 (the equivalent of Mitsuba 0.6's default `direct`).
std::shared_ptr<Scene> loadScene(const std::string& path, const Defines& defines = {}, const BuildOptions& options = {});

}  // namespace lp
