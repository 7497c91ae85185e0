// The user's own robot profile, as `aisketch calibrate` writes it: a copy of a shipped profile with the
// measured paper plane, pen clearance, drawing speed and G0 acceleration (each with "calibration" as
// its source) and what the board's EEPROM now holds. It is never written over a shipped profile.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace aisketch {

// $XDG_CONFIG_HOME/aisketch/robots/my_arm.json, else ~/.config/aisketch/robots/my_arm.json; empty
// where neither is set.
std::string default_user_profile_path();

// Whether path is, or lies beside, one of the profiles the project ships (data/robots/).
bool is_shipped_profile_path(const std::string& path);

// Throws InputError for an empty path or a shipped profile's (before any work that the path would
// throw away).
void check_user_profile_path(const std::string& path);

// Validates j as a robot profile (load_robot_profile's checks, the workcell's included), then writes it
// to path through a temporary file and a rename, creating the folder. Throws InputError for a shipped
// profile's path or an unwritable one, ConfigError (naming the field) for a profile that does not load.
void write_user_profile(const nlohmann::json& j, const std::string& path);

}  // namespace aisketch
