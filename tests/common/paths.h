// Where tests find the project's files and the read-only ../shared folder.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <string>

namespace lptest {

inline std::string sourceDir() { return LIGHTPATH_SOURCE_DIR; }
inline std::string binaryDir() { return LIGHTPATH_BINARY_DIR; }
inline std::string lightpathExe() { return binaryDir() + "/lightpath"; }
// $LIGHTPATH_SHARED, else ../shared beside the source tree.
inline std::string sharedDir() {
  if (const char* env = std::getenv("LIGHTPATH_SHARED")) return env;
  return (std::filesystem::path(sourceDir()).parent_path() / "shared").string();
}
inline bool haveShared() { return std::filesystem::is_directory(sharedDir() + "/scenes"); }

}  // namespace lptest

// Skips the current test with a printed reason when ../shared is absent.
#define LP_REQUIRE_SHARED()                                                                      \
  do {                                                                                           \
    if (!lptest::haveShared())                                                                   \
      GTEST_SKIP() << "../shared not found at " << lptest::sharedDir() << " (set LIGHTPATH_SHARED)"; \
  } while (0)
