// The text of one scene file and the mapping from byte offsets (as pugixml reports them) to
// line:column, so every error can point at the tag or attribute it is about.
#pragma once
#include "core/error.h"
#include <cstddef>
#include <string>
#include <vector>

namespace lp::xml {

class SourceText {
 public:
  SourceText(std::string path, std::string text);
  // Reads a whole file; a missing or unreadable file is a LoadError at `requestedAt` naming it.
  static SourceText fromFile(const std::string& path, const SourceLocation& requestedAt = {});

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  // 1-based line and column of a byte offset; offsets past the end clamp to the last character.
  SourceLocation at(std::ptrdiff_t offset) const;
  // Offset of the attribute `name` inside the start tag that begins at `tagOffset` (the '<'),
  // or `tagOffset` itself when it cannot be found.
  std::ptrdiff_t attributeOffset(std::ptrdiff_t tagOffset, const std::string& name) const;

 private:
  std::string path_, text_;
  std::vector<std::size_t> lineStarts_;  // offset of the first character of each line
};

}  // namespace lp::xml
