#include "core/stats.h"
#include <memory>
#include <mutex>
#include <vector>

namespace lp {

namespace {
// A cache line each: two render threads' counters, incremented at every ray, never share one.
struct alignas(64) ThreadCounters {
  Counters counters;
};
std::mutex registryMutex;
// Kept after a thread ends: its counts still belong to the totals.
std::vector<std::unique_ptr<ThreadCounters>>& registry() {
  static std::vector<std::unique_ptr<ThreadCounters>> all;
  return all;
}
Counters* registerThread() {
  auto c = std::make_unique<ThreadCounters>();  // aligned new (C++17)
  std::lock_guard<std::mutex> lock(registryMutex);
  Counters* mine = &c->counters;
  registry().push_back(std::move(c));
  return mine;
}
}  // namespace

Counters& threadCounters() {
  // A plain pointer in initial-exec TLS: one load relative to the thread pointer per call, where
  // a thread_local with a dynamic initialiser in a shared library cost a __tls_get_addr call and
  // an initialisation check (twice a ray; about 1% of a bdpt profile). The core library is linked
  // by the programs that use it, not opened with dlopen, so its thread-local block is static.
  static thread_local Counters* mine __attribute__((tls_model("initial-exec"))) = nullptr;
  if (!mine) mine = registerThread();
  return *mine;
}

Counters totalCounters() {
  std::lock_guard<std::mutex> lock(registryMutex);
  Counters sum;
  for (const auto& c : registry()) sum += c->counters;
  return sum;
}

void resetCounters() {
  std::lock_guard<std::mutex> lock(registryMutex);
  for (const auto& c : registry()) c->counters = Counters{};
}

}  // namespace lp
