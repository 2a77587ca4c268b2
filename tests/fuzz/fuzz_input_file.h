// What the fuzz targets share: each input is written to a file in a private scratch folder, so
// that the loaders run exactly as they do on a user's file (by path, through the same checks),
// and a LoadError is the one acceptable way for an input to fail. Anything else that leaves a
// target (another exception, a crash, a sanitizer report, a hang, unbounded memory) is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace lpfuzz {

// A folder of this process's own under $TMPDIR (or /tmp), made once.
inline const std::string& scratchFolder() {
  static const std::string folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/lightpath-fuzz-" + std::to_string(getpid());
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec) std::abort();
    return path;
  }();
  return folder;
}

// Writes the input as <scratch>/input.<extension> and returns the path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = scratchFolder() + "/input." + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();
  return path;
}

}  // namespace lpfuzz
