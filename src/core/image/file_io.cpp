// Whole-file reads and atomic whole-file writes for the image formats.
#include "core/error.h"
#include "core/image/image_io_internal.h"
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <unistd.h>

namespace lp::image_io {

namespace {

std::string systemReason(int errorNumber) { return std::strerror(errorNumber); }

}  // namespace

std::vector<uint8_t> readFileBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec) &&
      !std::filesystem::is_directory(path, ec))  // a device or FIFO: endless or blocking reads
    throw LoadError("cannot read image file '" + path + "': not a regular file (a device, pipe or socket)");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw LoadError("cannot open image file '" + path + "': " + systemReason(errno));
  std::vector<uint8_t> bytes;
  uint8_t buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof(buffer), file)) > 0) bytes.insert(bytes.end(), buffer, buffer + got);
  const bool failed = std::ferror(file) != 0;
  const int readErrno = errno;
  std::fclose(file);
  // A folder opens fine with fopen on Linux but fails to read (EISDIR).
  if (failed) throw LoadError("cannot read image file '" + path + "': " + systemReason(readErrno));
  return bytes;
}

void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  // A device or FIFO that exists (-o /dev/null, a pipe to another program) is written into
  // directly: renaming a finished file onto it would replace the device with a regular file
  // (as root, /dev/null itself), and a stream has no half-written state to protect.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  const bool special = !ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
                       !std::filesystem::is_directory(status);
  const std::string temporary = special ? path : path + ".tmp-" + std::to_string(long(::getpid()));
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw LoadError("cannot write image file '" + path + "': " + systemReason(errno));
  bool ok = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  int failure = ok ? 0 : errno;
  ok = (std::fflush(file) == 0) && ok;
  if (!ok && failure == 0) failure = errno;
  // fclose reports errors delayed by the kernel (e.g. a full disk on a network file system).
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    failure = errno;
  }
  if (ok && !special && std::rename(temporary.c_str(), path.c_str()) != 0) {
    ok = false;
    failure = errno;
  }
  if (!ok) {
    if (!special) std::remove(temporary.c_str());
    throw LoadError("cannot write image file '" + path + "': " + systemReason(failure));
  }
}

std::string lowerCaseExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace lp::image_io
