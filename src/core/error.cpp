#include "core/error.h"

namespace lp {

std::string SourceLocation::str() const {
  if (file.empty()) return "";
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

std::string boundedMessage(const std::string& message) {
  constexpr size_t Head = 600, Tail = 300;
  if (message.size() <= Head + Tail + 100) return message;
  return message.substr(0, Head) + " [... " + std::to_string(message.size() - Head - Tail) + " characters left out ...] " +
         message.substr(message.size() - Tail);
}

std::string LoadError::describe() const {
  const std::string loc = where_.str();
  return (loc.empty() ? std::string() : loc + ": ") + "error: " + what();
}

}  // namespace lp
