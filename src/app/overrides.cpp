#include "overrides.h"
#include "core/error.h"
#include "core/log.h"
#include <cstdlib>

namespace lp::app {

namespace {
bool namesIntegrator(const XmlNode& root) {
  for (const XmlChild& c : root.children)
    if (c.node->kind == ObjectKind::Integrator) return true;
  return false;
}
}  // namespace

void overrideIntegrator(XmlNode& root, const std::string& type) {
  if (type.empty()) return;
  for (XmlChild& child : root.children) {
    if (child.node->kind == ObjectKind::Integrator) {
      child.node->type = type;
      child.node->props.setPluginType(type);
      return;
    }
  }
  auto node = std::make_shared<XmlNode>();
  node->tag = "integrator";
  node->kind = ObjectKind::Integrator;
  node->type = type;
  node->location = root.location;
  node->props.setPluginType(type);
  node->props.setLocation(root.location);
  root.children.push_back(XmlChild{"", node, root.location});
}

void setIntegratorSwitch(XmlNode& root, const std::string& name) {
  for (XmlChild& child : root.children)
    if (child.node->kind == ObjectKind::Integrator) {
      child.node->props.setBool(name, true, child.node->location);
      return;
    }
  throw LoadError(root.location, "--" + name + " needs an integrator: the scene names none (use -i, e.g. -i bdpt)");
}

void setIntegratorParameter(XmlNode& root, const std::string& name, const std::string& value) {
  for (XmlChild& child : root.children)
    if (child.node->kind == ObjectKind::Integrator) {
      Properties& p = child.node->props;
      const SourceLocation& at = child.node->location;
      char* end = nullptr;
      if (value == "true" || value == "false") {
        p.setBool(name, value == "true", at);
      } else if (const long long i = std::strtoll(value.c_str(), &end, 10); !value.empty() && *end == '\0') {
        p.setInt(name, i, at);
      } else if (const double f = std::strtod(value.c_str(), &end); !value.empty() && *end == '\0') {
        p.setFloat(name, f, at);
      } else {
        p.setString(name, value, at);
      }
      return;
    }
  throw LoadError(root.location, "-P " + name + " needs an integrator: the scene names none (use -i, e.g. -i bdpt)");
}

void addDefaultIntegrator(XmlNode& root) {
  if (namesIntegrator(root)) return;
  // Mitsuba 0.6 falls back to its `direct` integrator; path with maxDepth 2 computes the same
  // quantity (emitters seen directly plus direct illumination, with MIS).
  overrideIntegrator(root, "path");
  for (XmlChild& c : root.children)
    if (c.node->kind == ObjectKind::Integrator && !c.node->props.has("maxDepth")) c.node->props.setInt("maxDepth", 2, root.location);
  logInfo("the scene names no integrator: using path with maxDepth 2 (direct illumination, as Mitsuba's default)");
}

}  // namespace lp::app
