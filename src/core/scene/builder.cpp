#include "core/scene/builder.h"
#include "core/file_cache.h"
#include "core/float_mode.h"
#include "core/interrupt.h"
#include "core/log.h"
#include "core/plugin/plugin.h"
#include <tbb/task_group.h>
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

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
    ObjectPtr obj = construct(*node, [this](const XmlNodePtr& child) { return instantiate(child); });
    inProgress_.erase(node.get());
    built_[node.get()] = obj;
    return obj;
  }

  // The object of one node from its children's objects (childObject), with the report of the
  // parameters it did not read.
  template <class ChildObject>
  static ObjectPtr construct(const XmlNode& node, ChildObject&& childObject) {
    Properties props = node.props;
    props.setPluginType(node.type);
    props.setId(node.id);
    props.setLocation(node.location);
    for (const XmlChild& child : node.children) {
      ObjectPtr obj = childObject(child.node);
      if (child.name.empty()) props.addChild(obj, child.location);
      else props.setObject(child.name, obj, child.location);
    }
    ObjectPtr obj;
    if (node.kind == ObjectKind::Scene) obj = std::make_shared<Scene>(props);
    else obj = PluginRegistry::instance().create(node.kind, node.type, props);
    reportUnread(props, node);
    return obj;
  }

 public:
  // Builds every object below the root before the sequential build asks for it, each as soon
  // as its children are built, on the threads the render will use: the meshes and images of a
  // scene load at the same time instead of one after another (most of a large scene's load
  // time). Warnings are kept per object and printed in the sequential build's order, so the
  // output does not depend on the thread count. Returns false, keeping nothing, on any failure
  // (an error, a reference cycle, -w, an interrupt): the sequential build then reports it as
  // it always has, at the same place with the same message.
  bool prebuild(const XmlNodePtr& root) {
    struct Job {
      const XmlNode* node = nullptr;
      std::vector<size_t> children, parents;
      std::atomic<int> pending{0};
      ObjectPtr object;
      std::vector<KeptWarning> warnings;
    };
    // The nodes in the order the sequential build creates them (children first, in file
    // order); a cycle leaves the sequential build to report it.
    std::unordered_map<const XmlNode*, size_t> index;
    std::deque<Job> jobs;
    std::set<const XmlNode*> onPath;
    bool cycle = false;
    auto visit = [&](auto&& self, const XmlNode* node) -> size_t {
      auto found = index.find(node);
      if (found != index.end()) return found->second;
      if (!onPath.insert(node).second) {
        cycle = true;
        return 0;
      }
      std::vector<size_t> children;
      for (const XmlChild& child : node->children) {
        children.push_back(self(self, child.node.get()));
        if (cycle) return 0;
      }
      onPath.erase(node);
      const size_t i = jobs.size();
      jobs.emplace_back();
      jobs[i].node = node;
      jobs[i].children = std::move(children);
      index[node] = i;
      return i;
    };
    for (const XmlChild& child : root->children) {
      visit(visit, child.node.get());
      if (cycle) return false;
    }
    auto& registry = PluginRegistry::instance();
    try {
      for (const Job& job : jobs)
        if (job.node->kind == ObjectKind::Scene || !registry.exists(job.node->kind, job.node->type)) return false;
    } catch (...) {
      return false;  // a library that fails to load: reported by the sequential build, in file order
    }
    for (size_t i = 0; i < jobs.size(); ++i)
      for (size_t c : jobs[i].children) jobs[c].parents.push_back(i);
    for (Job& job : jobs) {
      // A shape tells its emitter which shape it is (Shape::setEmitter): one emitter shared by
      // two shapes is an error that only the sequential build reports reliably.
      if (job.node->kind == ObjectKind::Emitter && job.parents.size() > 1) return false;
      job.pending = int(job.children.size());
    }

    std::atomic<bool> failed{false};
    tbb::task_group group;
    std::function<void(size_t)> run = [&](size_t i) {
      Job& job = jobs[i];
      if (!failed.load(std::memory_order_relaxed)) {
        try {
          if (interruptRequested()) throw Interrupted();
          WarningCapture capture(job.warnings);
          job.object = construct(*job.node, [&](const XmlNodePtr& child) { return jobs[index.at(child.get())].object; });
        } catch (...) {
          failed = true;
        }
      }
      for (size_t p : job.parents)
        if (jobs[p].pending.fetch_sub(1, std::memory_order_acq_rel) == 1) group.run([&run, p] { run(p); });
    };
    for (size_t i = 0; i < jobs.size(); ++i)
      if (jobs[i].children.empty()) group.run([&run, i] { run(i); });
    group.wait();
    if (failed) return false;
    for (Job& job : jobs) {
      printKept(job.warnings);
      built_[job.node] = job.object;
    }
    return true;
  }

 private:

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

std::shared_ptr<Scene> buildScene(const XmlNodePtr& root, BuildReport* report) {
  if (root->kind != ObjectKind::Scene) throw LoadError(root->location, "the root element must be <scene>");
  const auto start = std::chrono::steady_clock::now();
  const RenderFloatMode floatMode;  // the objects computed in the mode they are rendered in
  Builder builder;
  bool parallel = false;
  {
    // Parsed files are dropped before the scene builds its acceleration structure.
    const FileCacheScope cacheWhileBuilding;
    parallel = builder.prebuild(root);
  }
  auto scene = std::dynamic_pointer_cast<Scene>(builder.instantiate(root));
  if (report) {
    report->parallel = parallel;
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return scene;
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
