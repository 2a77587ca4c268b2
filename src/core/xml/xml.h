// Reads Mitsuba 0.5/0.6 scene files into a tree of object nodes. Values become Properties;
// nested objects and <ref>s become children. Nothing is instantiated here (see
// scene/builder.h), so a tree can be inspected, edited (-i replaces the integrator type) and
// reported on (which plugins it needs) before any plugin is loaded.
#pragma once
#include "core/error.h"
#include "core/object.h"
#include "core/properties.h"
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lp {

struct XmlNode;
using XmlNodePtr = std::shared_ptr<XmlNode>;

struct XmlChild {
  std::string name;       // the child's name="..." (or the <ref name="...">), may be empty
  XmlNodePtr node;        // shared when the child is a <ref> to an object with an id
  SourceLocation location;  // of the child tag or the <ref> tag
};

struct XmlNode {
  std::string tag;       // "scene", "bsdf", "shape", "emitter", "texture", "sensor", ...
  ObjectKind kind = ObjectKind::Unknown;
  std::string type;      // plugin name after $-substitution ("" for <scene>)
  std::string id;        // may be empty
  SourceLocation location;
  Properties props;      // plugin type, id and location are set on it too
  std::vector<XmlChild> children;  // in file order
};

using Defines = std::map<std::string, std::string>;

// Parses a scene file. `defines` (-D name=value) override <default> values. Includes are
// resolved relative to the including file. Throws LoadError with file:line:col.
XmlNodePtr parseSceneFile(const std::string& path, const Defines& defines = {});
// Same for text in memory; `path` is used for messages and to resolve relative includes.
XmlNodePtr parseSceneString(const std::string& text, const std::string& path, const Defines& defines = {});

// Every (kind, type) pair the tree names, each once, in file order (for "missing plugins").
std::vector<std::pair<ObjectKind, std::string>> pluginsNamed(const XmlNode& root);

}  // namespace lp
