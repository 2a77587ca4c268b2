#include "core/stats.h"
#include <memory>
#include <mutex>
#include <vector>

namespace lp {

namespace {
std::mutex registryMutex;
std::vector<std::shared_ptr<Counters>>& registry() {
  static std::vector<std::shared_ptr<Counters>> all;
  return all;
}
}  // namespace

Counters& threadCounters() {
  thread_local std::shared_ptr<Counters> mine = [] {
    auto c = std::make_shared<Counters>();
    std::lock_guard<std::mutex> lock(registryMutex);
    registry().push_back(c);
    return c;
  }();
  return *mine;
}

Counters totalCounters() {
  std::lock_guard<std::mutex> lock(registryMutex);
  Counters sum;
  for (const auto& c : registry()) sum += *c;
  return sum;
}

void resetCounters() {
  std::lock_guard<std::mutex> lock(registryMutex);
  for (const auto& c : registry()) *c = Counters{};
}

}  // namespace lp
