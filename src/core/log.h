// Minimal logging to stderr. Warnings can be promoted to errors (-w).
#pragma once
#include "core/error.h"
#include <string>
#include <vector>

namespace lp {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3 };

struct LogConfig {
  LogLevel level = LogLevel::Info;
  bool warningsAreErrors = false;
};
LogConfig& logConfig();

void logInfo(const std::string& message);
void logDebug(const std::string& message);
// Prints "file:line:col: warning: message"; throws a LoadError instead under -w.
void logWarning(const SourceLocation& where, const std::string& message);
size_t warningCount();

// A warning kept instead of printed.
struct KeptWarning {
  SourceLocation where;
  std::string message;
};
// While one lives, logWarning() on this thread appends to `into` instead of printing or
// counting (under -w it still throws). The parallel scene build keeps each object's warnings
// so that it can print them in the order the sequential build would, with printKept().
class WarningCapture {
 public:
  explicit WarningCapture(std::vector<KeptWarning>& into);
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;

 private:
  std::vector<KeptWarning>* previous_;
};
// Prints and counts kept warnings as logWarning() would have.
void printKept(const std::vector<KeptWarning>& kept);

}  // namespace lp
