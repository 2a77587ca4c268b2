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
// $LIGHTPATH_REQUIRE_SHARED set and not "0" (CI sets it): a machine without ../shared must not
// pass by skipping every reference test, so there the tests that need it fail instead.
inline bool sharedRequired() {
  const char* env = std::getenv("LIGHTPATH_REQUIRE_SHARED");
  return env && *env && std::string(env) != "0";
}

}  // namespace lptest

// Every test that reads ../shared starts with this: without the folder it skips with the
// reason, or fails with it under LIGHTPATH_REQUIRE_SHARED.
#define LP_REQUIRE_SHARED()                                                                          \
  do {                                                                                               \
    if (!lptest::haveShared()) {                                                                     \
      if (lptest::sharedRequired())                                                                  \
        GTEST_FAIL() << "../shared not found at " << lptest::sharedDir()                             \
                     << " and LIGHTPATH_REQUIRE_SHARED is set (set LIGHTPATH_SHARED to the folder)"; \
      GTEST_SKIP() << "../shared not found at " << lptest::sharedDir() << " (set LIGHTPATH_SHARED)";  \
    }                                                                                                \
  } while (0)
