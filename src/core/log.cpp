#include "core/log.h"
#include <atomic>
#include <iostream>
#include <mutex>

namespace lp {

namespace {
std::mutex logMutex;
std::atomic<size_t> warnings{0};
thread_local std::vector<KeptWarning>* keptWarnings = nullptr;  // set by a WarningCapture
}  // namespace

LogConfig& logConfig() {
  static LogConfig config;
  return config;
}

void logInfo(const std::string& message) {
  if (logConfig().level > LogLevel::Info) return;
  std::lock_guard<std::mutex> lock(logMutex);
  std::cerr << message << "\n";
}

void logDebug(const std::string& message) {
  if (logConfig().level > LogLevel::Debug) return;
  std::lock_guard<std::mutex> lock(logMutex);
  std::cerr << message << "\n";
}

void logWarning(const SourceLocation& where, const std::string& message) {
  if (logConfig().warningsAreErrors) throw LoadError(where, message + " (warnings are errors: -w)");
  if (keptWarnings) {
    keptWarnings->push_back(KeptWarning{where, message});
    return;
  }
  ++warnings;
  if (logConfig().level > LogLevel::Warn) return;
  std::lock_guard<std::mutex> lock(logMutex);
  const std::string loc = where.str();
  std::cerr << (loc.empty() ? "" : loc + ": ") << "warning: " << message << "\n";
}

size_t warningCount() { return warnings.load(); }

WarningCapture::WarningCapture(std::vector<KeptWarning>& into) : previous_(keptWarnings) { keptWarnings = &into; }
WarningCapture::~WarningCapture() { keptWarnings = previous_; }

void printKept(const std::vector<KeptWarning>& kept) {
  for (const KeptWarning& w : kept) logWarning(w.where, w.message);
}

}  // namespace lp
