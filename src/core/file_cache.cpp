#include "core/file_cache.h"
#include <tbb/task_arena.h>
#include <future>
#include <map>
#include <mutex>

namespace lp {

namespace {
using Value = std::shared_ptr<const void>;
std::mutex cacheMutex;
int scopes = 0;                                       // live FileCacheScopes
std::map<std::string, std::shared_future<Value>> cache;  // a null value: the load failed
}  // namespace

namespace detail {

Value cachedLoadErased(const std::string& key, const std::function<Value()>& load) {
  std::promise<Value> promise;
  std::shared_future<Value> pending;
  bool caching = true;
  {
    std::lock_guard<std::mutex> lock(cacheMutex);
    caching = scopes > 0;
    if (caching) {
      auto it = cache.find(key);
      if (it != cache.end()) pending = it->second;
      else cache.emplace(key, promise.get_future().share());
    }
  }
  if (!caching) return load();
  if (pending.valid()) {
    Value v = pending.get();
    return v ? v : load();
  }
  try {
    // Isolated: while its own parallel work runs, this thread takes no other object's task,
    // which might wait for this very key.
    Value v;
    tbb::this_task_arena::isolate([&] { v = load(); });
    promise.set_value(v);
    return v;
  } catch (...) {
    promise.set_value(nullptr);
    std::lock_guard<std::mutex> lock(cacheMutex);
    cache.erase(key);
    throw;
  }
}

}  // namespace detail

FileCacheScope::FileCacheScope() {
  std::lock_guard<std::mutex> lock(cacheMutex);
  ++scopes;
}

FileCacheScope::~FileCacheScope() {
  std::lock_guard<std::mutex> lock(cacheMutex);
  if (--scopes == 0) cache.clear();
}

}  // namespace lp
