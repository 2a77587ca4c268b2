// Helpers for the XML reader tests: parse a snippet wrapped in <scene>, and check that a
// LoadError carries the expected file:line:col and a phrase of its message.
#pragma once
#include "core/xml/xml.h"
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

namespace lptest {

// The snippet starts on line 2 of "mem.xml" (line 1 is the <scene> tag).
inline lp::XmlNodePtr parseSnippet(const std::string& body, const lp::Defines& defines = {}) {
  return lp::parseSceneString("<scene version=\"0.6.0\">\n" + body + "\n</scene>\n", "mem.xml", defines);
}

inline std::string loadErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const lp::LoadError& e) {
    return e.describe();
  }
  return "(no LoadError)";
}

// Asserts that f throws a LoadError whose printed form starts with `where` (a prefix of
// "file:line:col", ending where a ':' follows; "" for errors without a location) and contains
// `phrase`.
#define EXPECT_LOAD_ERROR(statement, where, phrase)                                          \
  do {                                                                                       \
    const std::string message_ = lptest::loadErrorOf([&] { statement; });                    \
    const std::string where_ = (where);                                                      \
    if (where_.empty()) {                                                                    \
      EXPECT_EQ(message_.rfind("error: ", 0), 0u) << message_;                               \
    } else {                                                                                 \
      EXPECT_EQ(message_.rfind(where_ + ":", 0), 0u) << message_;                            \
      EXPECT_NE(message_.find(": error: "), std::string::npos) << message_;                  \
    }                                                                                        \
    EXPECT_NE(message_.find(phrase), std::string::npos) << message_;                         \
  } while (0)

// A fresh folder under the system temp folder, removed at destruction.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("lp-xml-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string write(const std::string& relative, const std::string& text) const {
    const auto p = path_ / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& relative) const { return (path_ / relative).string(); }

 private:
  std::filesystem::path path_;
};

inline const lp::XmlNode& childNode(const lp::XmlNode& n, size_t i) { return *n.children.at(i).node; }

}  // namespace lptest
