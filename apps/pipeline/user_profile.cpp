#include "apps/pipeline/user_profile.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "apps/pipeline/data_paths.hpp"
#include "core/input_error.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

namespace fs = std::filesystem;

std::string default_user_profile_path() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return (fs::path(xdg) / "aisketch" / "robots" / "my_arm.json").string();
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".config" / "aisketch" / "robots" / "my_arm.json").string();
  return {};
}

bool is_shipped_profile_path(const std::string& path) {
  std::error_code ec;
  const fs::path shipped = fs::weakly_canonical(fs::path(data_dir()) / "robots", ec);
  if (ec) return false;
  const fs::path folder = fs::weakly_canonical(fs::absolute(path).parent_path(), ec);
  return !ec && folder == shipped;
}

void check_user_profile_path(const std::string& path) {
  if (path.empty()) throw InputError("no path for the user's profile: give -o, or set HOME or XDG_CONFIG_HOME");
  if (is_shipped_profile_path(path)) {
    throw InputError("'" + path +
                     "' is where the shipped profiles live; calibrate writes the user's own profile elsewhere (-o)");
  }
}

void write_user_profile(const nlohmann::json& j, const std::string& path) {
  check_user_profile_path(path);
  robot_profile_from_json(j);  // the fields, before anything is written
  const fs::path target = fs::absolute(path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) throw InputError("cannot create '" + target.parent_path().string() + "': " + ec.message());
  const fs::path tmp = target.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + tmp.string() + "'");
    out << j.dump(2) << "\n";
    if (!out.flush()) throw InputError("cannot write '" + tmp.string() + "'");
  }
  try {
    load_robot_profile(tmp.string());  // the workcell's checks too, on what was written
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("cannot write '" + target.string() + "'");
  }
}

}  // namespace aisketch
