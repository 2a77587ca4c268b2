#include "core/scene/builder.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include <map>
#include <set>

namespace lp {

namespace {

// Thrown when an object needs one whose error has already been reported (--check goes on after
// an error; the objects that depend on the failed one add nothing new).
struct AlreadyReported {};

class Builder {
 public:
  ObjectPtr instantiate(const XmlNodePtr& node) {
    auto it = built_.find(node.get());
    if (it != built_.end()) return it->second;
    if (failed_.count(node.get())) throw AlreadyReported{};
    try {
      return create(node);
    } catch (...) {
      failed_.insert(node.get());
      inProgress_.erase(node.get());
      throw;
    }
  }

  // Every top-level object of the scene in turn, then the scene itself; the first error of each
  // is kept and the rest go on. The scene, or null when there was an error.
  std::shared_ptr<Scene> buildCollecting(const XmlNodePtr& root, std::vector<LoadError>& errors) {
    for (const XmlChild& child : root->children) {
      try {
        instantiate(child.node);
      } catch (const LoadError& e) {
        errors.push_back(e);
      } catch (const AlreadyReported&) {
      }
    }
    if (!errors.empty()) return nullptr;
    try {
      return std::dynamic_pointer_cast<Scene>(instantiate(root));
    } catch (const LoadError& e) {
      errors.push_back(e);
    }
    return nullptr;
  }

 private:
  ObjectPtr create(const XmlNodePtr& node) {
    // Ctrl-C while a large scene loads: stop between objects instead of after the last one.
    if (interruptRequested()) throw Interrupted();
    if (inProgress_.count(node.get()))
      throw LoadError(node->location, "reference cycle through <" + node->tag + " id=\"" + node->id + "\">");
    inProgress_[node.get()] = true;
    Properties props = node->props;
    props.setPluginType(node->type);
    props.setId(node->id);
    props.setLocation(node->location);
    for (const XmlChild& child : node->children) {
      ObjectPtr obj = instantiate(child.node);
      if (child.name.empty()) props.addChild(obj, child.location);
      else props.setObject(child.name, obj, child.location);
    }
    ObjectPtr obj;
    if (node->kind == ObjectKind::Scene) obj = std::make_shared<Scene>(props);
    else obj = PluginRegistry::instance().create(node->kind, node->type, props);
    reportUnread(props, *node);
    inProgress_.erase(node.get());
    built_[node.get()] = obj;
    return obj;
  }

  static void reportUnread(const Properties& props, const XmlNode& node) {
    const std::string what = node.kind == ObjectKind::Scene ? std::string("the scene") : "\"" + node.type + "\"";
    for (const std::string& key : props.unreadKeys()) {
      if (props.type(key) == PropertyType::Object) {
        ObjectPtr o = props.getObject(key);
        logWarning(props.location(key), std::string("nested ") + (o ? kindName(o->kind()) : "object") +
                                            (key.rfind("_child", 0) == 0 ? "" : " \"" + key + "\"") + " is not used by " + what);
      } else {
        logWarning(props.location(key), "parameter \"" + key + "\" is not used by " + what);
      }
    }
  }

  std::map<const XmlNode*, ObjectPtr> built_;
  std::map<const XmlNode*, bool> inProgress_;
  std::set<const XmlNode*> failed_;
};

void collectMissing(const XmlNode& node, std::map<std::pair<int, std::string>, bool>& seen, std::vector<LoadError>& out) {
  if (node.kind != ObjectKind::Scene) {
    auto key = std::make_pair(int(node.kind), node.type);
    if (!seen.count(key)) {
      seen[key] = true;
      auto& registry = PluginRegistry::instance();
      if (!registry.exists(node.kind, node.type)) {
        std::string names;
        for (const auto& n : registry.available(node.kind)) names += (names.empty() ? "" : ", ") + n;
        out.emplace_back(node.location, std::string("unknown ") + kindName(node.kind) + " plugin \"" + node.type +
                                            "\"; available: " + (names.empty() ? "(none)" : names));
      }
    }
  }
  for (const XmlChild& c : node.children) collectMissing(*c.node, seen, out);
}
}  // namespace

std::vector<LoadError> missingPlugins(const XmlNode& root) {
  std::map<std::pair<int, std::string>, bool> seen;
  std::vector<LoadError> out;
  collectMissing(root, seen, out);
  return out;
}

std::shared_ptr<Scene> buildScene(const XmlNodePtr& root) {
  if (root->kind != ObjectKind::Scene) throw LoadError(root->location, "the root element must be <scene>");
  Builder builder;
  return std::dynamic_pointer_cast<Scene>(builder.instantiate(root));
}

std::shared_ptr<Scene> buildSceneReportingAll(const XmlNodePtr& root, std::vector<LoadError>& errors) {
  if (root->kind != ObjectKind::Scene) {
    errors.emplace_back(root->location, "the root element must be <scene>");
    return nullptr;
  }
  Builder builder;
  return builder.buildCollecting(root, errors);
}

ObjectPtr buildObject(const XmlNodePtr& node) {
  Builder builder;
  return builder.instantiate(node);
}

std::shared_ptr<Scene> loadScene(const std::string& path, const Defines& defines) {
  return buildScene(parseSceneFile(path, defines));
}

}  // namespace lp
