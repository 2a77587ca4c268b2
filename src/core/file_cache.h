// One parse of a file that several objects of a scene name: veach-ajar's shapes use two of its
// OBJ files three times each (other transforms and materials), and living-room-2's textures
// one image four times; each was read as often as it was named. Caching is on only while a scene is built (a
// FileCacheScope, which buildScene holds) and everything is dropped when the build ends, so
// memory is not held past it and a file changed between two builds is read again.
#pragma once
#include <functional>
#include <memory>
#include <string>

namespace lp {

namespace detail {
std::shared_ptr<const void> cachedLoadErased(const std::string& key,
                                             const std::function<std::shared_ptr<const void>()>& load);
}

// The value for `key` (which names the file and every setting the parse depends on), from
// load() the first time. An object asking for a key another thread is loading waits for it;
// load() runs in an isolated tbb region, so its own parallel work never makes its thread take
// on a waiting object's task. A load that throws is not kept: everyone then loads for
// themselves, so each reports its own error at its own place in the scene. load() must not log
// warnings: a cache hit would skip them (the OBJ loader returns what to warn about instead).
template <class T, class Load>
std::shared_ptr<const T> cachedLoad(const std::string& key, Load&& load) {
  return std::static_pointer_cast<const T>(detail::cachedLoadErased(
      key, [&]() -> std::shared_ptr<const void> { return std::make_shared<const T>(load()); }));
}

// Caching on while one lives (they nest); the cache is emptied when the last one ends.
class FileCacheScope {
 public:
  FileCacheScope();
  ~FileCacheScope();
  FileCacheScope(const FileCacheScope&) = delete;
  FileCacheScope& operator=(const FileCacheScope&) = delete;
};

}  // namespace lp
