#include "apps/pipeline/data_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace aisketch {

namespace fs = std::filesystem;

namespace {

// <prefix>/share/aisketch/<name> beside an installed <prefix>/bin/aisketch, when it exists.
std::string installed_dir(const char* name) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  const fs::path dir = exe.parent_path().parent_path() / "share" / "aisketch" / name;
  return fs::is_directory(dir, ec) ? dir.string() : std::string();
}

}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("AISKETCH_DATA"); env && *env) return env;
  static const std::string installed = installed_dir("data");
  return installed.empty() ? AISKETCH_DEFAULT_DATA_DIR : installed;
}

std::string web_dir() {
  if (const char* env = std::getenv("AISKETCH_WEB"); env && *env) return env;
  static const std::string installed = installed_dir("web");
  return installed.empty() ? AISKETCH_DEFAULT_WEB_DIR : installed;
}

std::string shared_dir() {
  if (const char* env = std::getenv("AISKETCH_SHARED"); env && *env) return env;
  return (fs::path(AISKETCH_DEFAULT_DATA_DIR).parent_path().parent_path() / "shared").string();
}

std::string cache_dir() {
  if (const char* env = std::getenv("AISKETCH_CACHE"); env && *env)
    return std::string(env) == "off" ? std::string() : env;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "aisketch").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "aisketch").string();
  return {};
}

std::string resolve_robot_profile(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || fs::exists(name_or_path)) return name_or_path;
  std::string name = name_or_path;
  if (name.size() < 5 || name.substr(name.size() - 5) != ".json") name += ".json";
  return data_dir() + "/robots/" + name;
}

std::string default_station_db() { return data_dir() + "/station/jobs.db"; }

std::string terminal_token_file_for(const std::string& db) { return db + ".terminal-token"; }

}  // namespace aisketch
