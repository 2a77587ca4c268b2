#include "core/plugin/plugin.h"
#include "core/error.h"
#include <algorithm>
#include <deque>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <unistd.h>

#ifndef LIGHTPATH_DEFAULT_PLUGIN_DIR
#define LIGHTPATH_DEFAULT_PLUGIN_DIR ""
#endif

namespace fs = std::filesystem;

namespace lp {

namespace {
bool isLoadable(ObjectKind kind) { return kind == ObjectKind::Integrator || kind == ObjectKind::BSDF; }

std::string executableDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s.empty() ? "(none)" : s;
}
}  // namespace

PluginRegistry& PluginRegistry::instance() {
  static PluginRegistry registry;
  return registry;
}

void PluginRegistry::registerBuiltin(ObjectKind kind, const std::string& name, const std::string& description,
                                     std::function<ObjectPtr(const Properties&)> factory) {
  entries_.push_back(Entry{kind, name, description, "", std::move(factory)});
}

std::vector<std::string> PluginRegistry::searchPath() const {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("LIGHTPATH_PLUGIN_PATH")) {
    std::string s(env);
    size_t start = 0;
    while (start <= s.size()) {
      size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.push_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  const std::string exeDir = executableDir();
  if (!exeDir.empty()) dirs.push_back(exeDir + "/plugins");
  if (std::string(LIGHTPATH_DEFAULT_PLUGIN_DIR).size()) dirs.push_back(LIGHTPATH_DEFAULT_PLUGIN_DIR);
  return dirs;
}

std::string PluginRegistry::findLibraryFile(const std::string& name) const {
  if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos) return "";
  for (const auto& dir : searchPath()) {
    fs::path p = fs::path(dir) / (name + ".so");
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

PluginRegistry::Entry* PluginRegistry::findLoaded(ObjectKind kind, const std::string& name) {
  for (auto& e : entries_)
    if (e.kind == kind && e.name == name) return &e;
  return nullptr;
}

PluginRegistry::Entry* PluginRegistry::loadLibrary(ObjectKind kind, const std::string& name, const SourceLocation& where) {
  const std::string path = findLibraryFile(name);
  if (path.empty()) return nullptr;
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw LoadError(where, "cannot load plugin " + path + ": " + dlerror());
  using DescriptorFn = const PluginDescriptor* (*)();
  auto fn = reinterpret_cast<DescriptorFn>(dlsym(handle, "lightpath_plugin_descriptor"));
  if (!fn) throw LoadError(where, "plugin " + path + " does not export lightpath_plugin_descriptor()");
  const PluginDescriptor* d = fn();
  if (!d || d->abiVersion != PluginAbiVersion)
    throw LoadError(where, "plugin " + path + " was built for core ABI " + std::to_string(d ? d->abiVersion : -1) +
                               ", this core has ABI " + std::to_string(PluginAbiVersion) + ": rebuild it");
  if (kindFromTag(d->kind) != kind || name != d->name)
    throw LoadError(where, "plugin " + path + " is the " + d->kind + " \"" + d->name + "\", not the " +
                               kindName(kind) + " \"" + name + "\"");
  loadedPaths_.push_back(path);
  ObjectFactory create = d->create;
  entries_.push_back(Entry{kind, name, d->description ? d->description : "", path,
                           [create](const Properties& p) { return create(p); }});
  return &entries_.back();
}

ObjectPtr PluginRegistry::create(ObjectKind kind, const std::string& name, const Properties& props) {
  Entry* e = nullptr;
  {
    // Entries never move (a deque) and are never removed, so the factory runs unlocked: it may
    // create objects itself, and other threads build theirs meanwhile.
    std::lock_guard<std::mutex> lock(createMutex_);
    e = findLoaded(kind, name);
    if (!e && isLoadable(kind)) e = loadLibrary(kind, name, props.location());
  }
  if (!e)
    throw LoadError(props.location(), std::string("unknown ") + kindName(kind) + " plugin \"" + name +
                                          "\"; available: " + joinNames(available(kind)));
  ObjectPtr obj = e->factory(props);
  if (!obj || obj->kind() != kind)
    throw LoadError(props.location(), "plugin \"" + name + "\" did not create a " + kindName(kind));
  return obj;
}

bool PluginRegistry::exists(ObjectKind kind, const std::string& name) {
  return findLoaded(kind, name) || (isLoadable(kind) && !findLibraryFile(name).empty() &&
                                    [&] { return loadLibrary(kind, name, {}) != nullptr; }());
}

std::vector<std::string> PluginRegistry::available(ObjectKind kind) {
  std::vector<std::string> names;
  for (const auto& e : entries_)
    if (e.kind == kind) names.push_back(e.name);
  if (isLoadable(kind)) {
    for (const auto& dir : searchPath()) {
      std::error_code ec;
      for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->path().extension() != ".so") continue;
        const std::string stem = it->path().stem().string();
        if (std::find(names.begin(), names.end(), stem) != names.end()) continue;
        // Only list libraries of this kind: peek at the descriptor. The handle is closed, but the
        // library stays mapped (RTLD_NODELETE): unmapping code that registered itself elsewhere
        // in the process (the coverage counters of the fuzz build do) would leave those
        // pointers dangling.
        void* h = dlopen(it->path().c_str(), RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
        if (!h) continue;
        using DescriptorFn = const PluginDescriptor* (*)();
        auto fn = reinterpret_cast<DescriptorFn>(dlsym(h, "lightpath_plugin_descriptor"));
        if (fn && fn() && kindFromTag(fn()->kind) == kind) names.push_back(stem);
        dlclose(h);
      }
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<PluginInfo> PluginRegistry::describe(ObjectKind kind) {
  std::vector<PluginInfo> out;
  for (const auto& name : available(kind)) {
    Entry* e = findLoaded(kind, name);
    if (!e && isLoadable(kind)) e = loadLibrary(kind, name, {});
    if (e) out.push_back(PluginInfo{kind, e->name, e->description, e->path, !e->path.empty()});
  }
  return out;
}

std::vector<std::string> PluginRegistry::loadedLibraries() const { return loadedPaths_; }

}  // namespace lp
