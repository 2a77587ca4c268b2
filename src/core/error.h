// Errors that carry where in a scene file they come from.
#pragma once
#include <stdexcept>
#include <string>

namespace lp {

struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  bool valid() const { return !file.empty(); }
  // "file:line:col" (or just "file", or "" when unknown).
  std::string str() const;
};

// An error in the user's input: a scene file, a value, a missing file. main() prints it as
// "file:line:col: error: message" and exits non-zero.
// Messages quote the offending text, which a hostile file can make megabytes long: a message
// keeps its first 600 and last 300 characters (where the reason stands) around a count of what
// was left out.
std::string boundedMessage(const std::string& message);

class LoadError : public std::runtime_error {
 public:
  LoadError(SourceLocation where, const std::string& message)
      : std::runtime_error(boundedMessage(message)), where_(std::move(where)) {}
  explicit LoadError(const std::string& message) : std::runtime_error(boundedMessage(message)) {}
  const SourceLocation& where() const { return where_; }
  // The message with its location prefix, as printed to the user.
  std::string describe() const;

 private:
  SourceLocation where_;
};

}  // namespace lp
