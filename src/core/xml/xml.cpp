#include "core/xml/xml.h"
#include "core/xml/reader.h"
#include <set>

namespace lp {

XmlNodePtr parseSceneFile(const std::string& path, const Defines& defines) {
  const xml::SourceText source = xml::SourceText::fromFile(path);
  return xml::SceneReader(defines).read(source);
}

XmlNodePtr parseSceneString(const std::string& text, const std::string& path, const Defines& defines) {
  return xml::SceneReader(defines).read(xml::SourceText(path, text));
}

namespace {
void collectPlugins(const XmlNode& node, std::set<std::pair<ObjectKind, std::string>>& seen,
                    std::vector<std::pair<ObjectKind, std::string>>& out) {
  if (node.kind != ObjectKind::Scene && !node.type.empty() && seen.emplace(node.kind, node.type).second)
    out.emplace_back(node.kind, node.type);
  for (const XmlChild& c : node.children)
    if (c.node) collectPlugins(*c.node, seen, out);
}
}  // namespace

std::vector<std::pair<ObjectKind, std::string>> pluginsNamed(const XmlNode& root) {
  std::set<std::pair<ObjectKind, std::string>> seen;
  std::vector<std::pair<ObjectKind, std::string>> out;
  collectPlugins(root, seen, out);
  return out;
}

}  // namespace lp
