#include "core/error.h"

namespace lp {

std::string SourceLocation::str() const {
  if (file.empty()) return "";
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  return s;
}

std::string LoadError::describe() const {
  const std::string loc = where_.str();
  return (loc.empty() ? std::string() : loc + ": ") + "error: " + what();
}

}  // namespace lp
