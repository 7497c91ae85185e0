// Paths the tests use: the built aisketch binary, the project's data folder, and ../shared (optional).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace aisketch::testing {

inline std::string aisketch_binary() { return AISKETCH_TEST_BINARY; }
inline std::string data_dir() { return AISKETCH_TEST_DATA_DIR; }
inline std::string default_profile() { return data_dir() + "/robots/uarm_swift_pro_v4.json"; }

// $AISKETCH_SHARED, else the shared/ folder beside the repository; empty when absent.
inline std::string shared_dir() {
  if (const char* env = std::getenv("AISKETCH_SHARED"); env && *env) return std::filesystem::exists(env) ? env : "";
  const std::string beside = std::string(AISKETCH_TEST_SOURCE_DIR) + "/../shared";
  return std::filesystem::exists(beside + "/README.md") ? beside : "";
}

// A fresh empty folder under the system temp dir, unique per test.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("aisketch-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// A temporary folder that removes itself, with a helper to drop files into it.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) : path_(temp_dir(name)) {}
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace aisketch::testing

#define AISKETCH_REQUIRE_SHARED(dir)                         \
  const std::string dir = ::aisketch::testing::shared_dir(); \
  if (dir.empty()) GTEST_SKIP() << "../shared (or $AISKETCH_SHARED) is absent: skipping corpus test"
