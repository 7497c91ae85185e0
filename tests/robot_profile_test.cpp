// Profile validation: the shipped profile loads; every missing, mistyped or out-of-range field is
// refused with a message that names it.
#include <gtest/gtest.h>

#include <fstream>

#include "io/json_fields.hpp"
#include "kinematics/robot_profile.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

nlohmann::json default_json() { return read_json_file(testing::default_profile()); }

std::string error_of(const nlohmann::json& j) {
  try {
    robot_profile_from_json(j);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotProfile, ShippedProfileHasTheFirmwareConstants) {
  const RobotProfile p = load_robot_profile(testing::default_profile());
  EXPECT_DOUBLE_EQ(p.geometry.lower_arm_mm, 142.07);
  EXPECT_DOUBLE_EQ(p.geometry.upper_arm_mm, 158.81);
  EXPECT_DOUBLE_EQ(p.geometry.shoulder_height_mm, 107.4);
  EXPECT_DOUBLE_EQ(p.limits.upper_arm[1], 119.9);
  EXPECT_DOUBLE_EQ(p.motion.joint_speed_deg_s.value, 133.0);
  EXPECT_NE(p.motion.draw_speed_mm_s.source.find("calibrate"), std::string::npos);
  EXPECT_DOUBLE_EQ(p.paper.width_mm(), 160.0);
}

// The G0 acceleration and the pen-down caps stay within the documented A = 0~5 unless the user's own
// calibration set them; the source is one of three names; firmware settings belong to 4.x profiles.
TEST(RobotProfile, FirmwareSettingsPastTheDocumentedRangeNeedACalibration) {
  const RobotProfile shipped = load_robot_profile(testing::default_profile());
  EXPECT_LE(shipped.firmware_settings.g0_accel.value, FirmwareSettings::kDocumentedMaxG0Accel);
  EXPECT_EQ(shipped.firmware_settings.g0_accel.source, LimitSource::Document);
  EXPECT_FALSE(shipped.firmware_settings.board_g0_accel) << "a shipped profile cannot know the user's board";
  for (const char* key : {"g0_accel", "pen_down_base_accel", "pen_down_arm_accel"}) {
    nlohmann::json j = default_json();
    j["firmware_settings"][key]["value"] = 6.0;
    const std::string err = error_of(j);
    EXPECT_NE(err.find(std::string("firmware_settings.") + key + ".value"), std::string::npos) << err;
    EXPECT_NE(err.find("documented"), std::string::npos) << err;
    j["firmware_settings"][key]["source"] = "calibration";
    EXPECT_EQ(error_of(j), "") << key;
    EXPECT_DOUBLE_EQ(robot_profile_from_json(j).firmware_settings.g0_accel.value,
                     std::string(key) == "g0_accel" ? 6.0 : 5.0);
  }
  nlohmann::json j = default_json();
  j["firmware_settings"]["g0_accel"]["source"] = "a forum post";
  EXPECT_NE(error_of(j).find("'document', 'measurement' or 'calibration'"), std::string::npos) << error_of(j);
  j = default_json();
  j["gcode"]["dialect"] = "grbl";
  EXPECT_NE(error_of(j).find("firmware 4.x profiles only"), std::string::npos) << error_of(j);
  j = default_json();
  j["paper"]["slope_x"] = 0.3;
  EXPECT_NE(error_of(j).find("paper.slope_x"), std::string::npos) << error_of(j);
}

TEST(RobotProfile, EveryMissingLeafIsNamed) {
  const nlohmann::json base = default_json();
  int checked = 0;
  const nlohmann::json leaves = base.flatten();
  for (const auto& item : leaves.items()) {
    const std::string pointer = item.key();  // e.g. /geometry/lower_arm_mm or /paper/x_mm/0
    const std::string parent = pointer.substr(0, pointer.rfind('/'));
    const std::string leaf = pointer.substr(pointer.rfind('/') + 1);
    const bool array_element = !leaf.empty() && std::isdigit(static_cast<unsigned char>(leaf[0]));
    const std::string removed = array_element ? parent : pointer;
    if (removed == "/source" || removed == "/pen/clearance_mm") continue;  // informational / optional with a default
    nlohmann::json j = base;
    nlohmann::json* holder = &j;
    std::string key;
    for (std::size_t at = 1; at <= removed.size();) {
      const std::size_t next = std::min(removed.find('/', at), removed.size());
      if (!key.empty()) holder = &(*holder)[key];
      key = removed.substr(at, next - at);
      at = next + 1;
    }
    holder->erase(key);
    std::string dotted = removed.substr(1);
    std::replace(dotted.begin(), dotted.end(), '/', '.');
    const std::string err = error_of(j);
    EXPECT_NE(err.find("'" + dotted + "'"), std::string::npos) << removed << " -> " << err;
    EXPECT_NE(err.find("missing"), std::string::npos) << err;
    ++checked;
  }
  EXPECT_GT(checked, 25);
}

TEST(RobotProfile, WrongTypesAndRangesAreNamed) {
  struct Case {
    std::string pointer;
    nlohmann::json value;
    std::string field;
  };
  const std::vector<Case> cases = {
      {"/geometry/lower_arm_mm", "long", "geometry.lower_arm_mm"},
      {"/geometry/upper_arm_mm", -5.0, "geometry.upper_arm_mm"},
      {"/joint_limits_deg/base", {180.0, 0.0}, "joint_limits_deg.base"},
      {"/joint_limits_deg/lower_arm", {1.0}, "joint_limits_deg.lower_arm"},
      {"/paper/x_mm", "wide", "paper.x_mm"},
      {"/pen/lift_mm", 0.0, "pen.lift_mm"},
      {"/home_mm", {200.0, 0.0, 1.0}, "home_mm"},
      {"/motion/draw_speed_mm_s/value", 0.0, "motion.draw_speed_mm_s.value"},
      {"/motion/joint_accel_deg_s2", 400.0, "motion.joint_accel_deg_s2"},
      {"/gcode/dialect", "marlin", "gcode.dialect"},
      // Firmware 4.10's own numbers: a 4.x profile may not contradict them.
      {"/gcode/max_feedrate", 120.0, "gcode.max_feedrate"},
      {"/gcode/joint_unit_deg", 60.0, "gcode.joint_unit_deg"},
      {"/name", 7, "name"},
  };
  for (const auto& c : cases) {
    nlohmann::json j = default_json();
    j[nlohmann::json::json_pointer(c.pointer)] = c.value;
    const std::string err = error_of(j);
    EXPECT_NE(err.find("'" + c.field + "'"), std::string::npos) << c.pointer << " -> " << err;
  }
}

TEST(RobotProfile, UnreadableAndMalformedFilesAreNamed) {
  EXPECT_THROW(load_robot_profile("/nonexistent/profile.json"), ConfigError);
  const auto dir = testing::temp_dir("profile");
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << "{ \"name\": ";
  try {
    load_robot_profile(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
  }
  // Found by fuzzing the training config: a number too large for a double made the JSON reader throw
  // out_of_range, which escaped as an internal error (exit 1) instead of naming the file.
  const std::string huge = (dir / "huge.json").string();
  std::ofstream(huge) << "{ \"name\": 13E911 }";
  try {
    load_robot_profile(huge);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aisketch
