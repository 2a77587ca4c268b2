#include "core/xml/source.h"
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lp::xml {

SourceText::SourceText(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
  lineStarts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') lineStarts_.push_back(i + 1);
}

SourceText SourceText::fromFile(const std::string& path, const SourceLocation& requestedAt) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw LoadError(requestedAt, "scene file \"" + path + "\" does not exist");
  if (fs::is_directory(path, ec)) throw LoadError(requestedAt, "scene file \"" + path + "\" is a directory");
  if (!fs::is_regular_file(path, ec))  // a device or FIFO would read forever or block in open()
    throw LoadError(requestedAt, "scene file \"" + path + "\" is not a regular file (a device, pipe or socket)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(requestedAt, "cannot open scene file \"" + path + "\": " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw LoadError(requestedAt, "cannot read scene file \"" + path + "\"");
  return SourceText(path, buffer.str());
}

SourceLocation SourceText::at(std::ptrdiff_t offset) const {
  SourceLocation loc;
  loc.file = path_;
  if (offset < 0) return loc;
  const std::size_t off = std::min<std::size_t>(std::size_t(offset), text_.empty() ? 0 : text_.size() - 1);
  // The last line start that is <= off.
  const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), off) - 1;
  loc.line = int(it - lineStarts_.begin()) + 1;
  loc.column = int(off - *it) + 1;
  return loc;
}

std::ptrdiff_t SourceText::attributeOffset(std::ptrdiff_t tagOffset, const std::string& name) const {
  if (tagOffset < 0 || std::size_t(tagOffset) >= text_.size()) return tagOffset;
  auto isNameChar = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.';
  };
  // Walk the start tag, skipping quoted values, until its closing '>'.
  char quote = 0;
  for (std::size_t i = std::size_t(tagOffset) + 1; i < text_.size(); ++i) {
    const char c = text_[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
      continue;
    }
    if (c == '>') break;
    if (text_.compare(i, name.size(), name) != 0 || isNameChar(text_[i - 1])) continue;
    std::size_t j = i + name.size();
    while (j < text_.size() && std::isspace(static_cast<unsigned char>(text_[j]))) ++j;
    if (j < text_.size() && text_[j] == '=') return std::ptrdiff_t(i);
  }
  return tagOffset;
}

}  // namespace lp::xml
