// Plugins: integrators and BSDFs are MODULE libraries (<name>.so) loaded by name on first use;
// everything else is built into the core and registered statically (builtin.h). A plugin
// exports exactly one C symbol returning its descriptor (see LP_EXPORT_PLUGIN).
#pragma once
#include "core/object.h"
#include "core/properties.h"
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace lp {

// Bumped whenever a core interface a plugin compiles against changes layout or meaning.
constexpr int PluginAbiVersion = 1;

using ObjectFactory = ObjectPtr (*)(const Properties&);

struct PluginDescriptor {
  int abiVersion;
  const char* kind;  // "integrator" or "bsdf"
  const char* name;
  const char* description;  // the doc block: one line summary, then "- param (type, default): meaning"
  ObjectFactory create;
};

struct PluginInfo {
  ObjectKind kind;
  std::string name, description, path;  // path empty for built-ins
  bool loaded = false;
};

class PluginRegistry {
 public:
  static PluginRegistry& instance();

  // Creates an object; loads the plugin library first when needed. Throws LoadError (at the
  // object's location) for an unknown name, listing the available ones. Safe to call from
  // several threads at once for names that exist (the parallel scene build checks them first);
  // the error path for an unknown name and the other members are not.
  ObjectPtr create(ObjectKind kind, const std::string& name, const Properties& props);
  bool exists(ObjectKind kind, const std::string& name);
  // All names of a kind: built-ins plus the <name>.so files in the plugin directories.
  std::vector<std::string> available(ObjectKind kind);
  std::vector<PluginInfo> describe(ObjectKind kind);
  // The plugin libraries loaded so far (for "loads only what a scene uses").
  std::vector<std::string> loadedLibraries() const;
  // Plugin directories, in search order: $LIGHTPATH_PLUGIN_PATH (':'-separated), then
  // <executable dir>/plugins, then the build's plugin directory.
  std::vector<std::string> searchPath() const;

  void registerBuiltin(ObjectKind kind, const std::string& name, const std::string& description,
                       std::function<ObjectPtr(const Properties&)> factory);

 private:
  PluginRegistry() = default;
  struct Entry {
    ObjectKind kind;
    std::string name, description, path;
    std::function<ObjectPtr(const Properties&)> factory;
  };
  Entry* findLoaded(ObjectKind kind, const std::string& name);
  Entry* loadLibrary(ObjectKind kind, const std::string& name, const SourceLocation& where);
  std::string findLibraryFile(const std::string& name) const;

  std::deque<Entry> entries_;  // a deque: factories may register more entries while running
  std::mutex createMutex_;     // create(): finding or loading the entry, not running its factory
  std::vector<std::string> loadedPaths_;
};

}  // namespace lp

#define LP_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

// Use once at the end of a plugin's .cpp: LP_EXPORT_PLUGIN(bsdf, "diffuse", Diffuse, "doc").
#define LP_EXPORT_PLUGIN(KIND, NAME, CLASS, DOC)                                                   \
  LP_PLUGIN_EXPORT const ::lp::PluginDescriptor* lightpath_plugin_descriptor() {                \
    static const ::lp::PluginDescriptor descriptor{                                            \
        ::lp::PluginAbiVersion, #KIND, NAME, DOC,                                              \
        [](const ::lp::Properties& props) -> ::lp::ObjectPtr { return std::make_shared<CLASS>(props); }}; \
    return &descriptor;                                                                        \
  }
