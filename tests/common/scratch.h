// Scratch folders for tests that write files: one per test (removed when the test ends) or one
// per test process (removed when the process exits).
#pragma once
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace lptest {

// An empty folder named after the running test: /tmp/lightpath-<tag>-<pid>-<suite>-<test>.
struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& tag) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           ("lightpath-" + tag + "-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
  // Writes `bytes` to a file in the folder and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream out(file(name), std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return file(name);
  }
  // Names of everything in the folder (to check that no temporary file is left).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path)) names.push_back(entry.path().filename().string());
    return names;
  }
};

// One folder per test process and tag, created on first use, removed when the process exits.
inline std::string processScratchDir(const std::string& tag) {
  struct Folder {
    std::string path;
    explicit Folder(const std::string& tag) {
      const auto p = std::filesystem::temp_directory_path() / ("lp_" + tag + "_test_" + std::to_string(::getpid()));
      std::filesystem::create_directories(p);
      path = p.string();
    }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static std::map<std::string, std::unique_ptr<Folder>> folders;
  auto& f = folders[tag];
  if (!f) f = std::make_unique<Folder>(tag);
  return f->path;
}

}  // namespace lptest
