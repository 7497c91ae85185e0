#include "apps/data_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace aisketch {

std::string data_dir() {
  if (const char* env = std::getenv("AISKETCH_DATA"); env && *env) return env;
  return AISKETCH_DEFAULT_DATA_DIR;
}

std::string web_dir() {
  if (const char* env = std::getenv("AISKETCH_WEB"); env && *env) return env;
  return AISKETCH_DEFAULT_WEB_DIR;
}

std::string shared_dir() {
  if (const char* env = std::getenv("AISKETCH_SHARED"); env && *env) return env;
  return (std::filesystem::path(AISKETCH_DEFAULT_DATA_DIR).parent_path().parent_path() / "shared").string();
}

std::string resolve_robot_profile(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || std::filesystem::exists(name_or_path)) return name_or_path;
  std::string name = name_or_path;
  if (name.size() < 5 || name.substr(name.size() - 5) != ".json") name += ".json";
  return data_dir() + "/robots/" + name;
}

}  // namespace aisketch
