// Minimal logging to stderr. Warnings can be promoted to errors (-w).
#pragma once
#include "core/error.h"
#include <string>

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

}  // namespace lp
