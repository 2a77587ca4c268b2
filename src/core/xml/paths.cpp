#include "core/xml/paths.h"
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace lp {

std::string resolvePath(const Properties& props, const std::string& key, bool mustExist) {
  const std::string value = props.getString(key);
  fs::path p(value);
  const SourceLocation& where = props.location(key);
  if (p.is_relative() && where.valid()) p = fs::path(where.file).parent_path() / p;
  const std::string path = p.lexically_normal().string();
  if (mustExist) {
    std::error_code ec;
    if (!fs::exists(p, ec)) throw LoadError(where, "file not found: " + path);
    if (fs::is_directory(p, ec)) throw LoadError(where, "\"" + value + "\" is a folder, not a file");
    // A device (/dev/zero reads forever), a FIFO (open blocks until a writer comes) or a socket
    // is refused before anything opens it.
    if (!fs::is_regular_file(p, ec))
      throw LoadError(where, "\"" + value + "\" is not a regular file (a device, pipe or socket)");
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw LoadError(where, "cannot read " + path);
  }
  return path;
}

}  // namespace lp
