// A robot profile: arm geometry, joint limits, workcell and motion caps, loaded from data/robots/*.json.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry.hpp"
#include "kinematics/firmware_constants.hpp"

namespace aisketch {

struct ArmGeometry {
  double lower_arm_mm = 142.07;
  double upper_arm_mm = 158.81;
  double shoulder_height_mm = 107.4;
  double base_to_shoulder_mm = 13.2;
  double tool_front_mm = 69.5;
  double tool_height_mm = 43.0;
};

// Degrees. elbow_interior is 180 − θa − θb, the angle between the two links.
struct JointLimits {
  std::array<double, 2> base{0.0, 180.0};
  std::array<double, 2> lower_arm{-4.0, 135.6};
  std::array<double, 2> upper_arm{-4.0, 119.9};
  std::array<double, 2> elbow_interior{10.0, 151.0};
  std::optional<double> min_y_mm;  // the uArm Metal's frame rejects targets with y below this (0)
};

// A motion cap and where its value comes from ("calibrate: …" until measured on a real arm).
struct MotionCap {
  double value = 0.0;
  std::string source;
};

struct MotionLimits {
  MotionCap draw_speed_mm_s{50.0, "calibrate"};
  MotionCap travel_speed_mm_s{150.0, "calibrate"};
  MotionCap cartesian_accel_mm_s2{800.0, "calibrate"};
  MotionCap joint_speed_deg_s{133.0, "calibrate"};
  MotionCap joint_accel_deg_s2{400.0, "calibrate"};
};

// The paper as a rectangle of the robot frame (x forward from the base, y to the left, z up), lying
// on a plane: z_mm at the rectangle's centre, rising by slope_x mm per mm of x and slope_y per mm of y
// (both 0 unless `aisketch calibrate` measured the user's paper).
struct PaperArea {
  std::array<double, 2> x_mm{130.0, 290.0};
  std::array<double, 2> y_mm{-80.0, 80.0};
  double z_mm = 0.0;
  double slope_x = 0.0, slope_y = 0.0;
  double width_mm() const { return y_mm[1] - y_mm[0]; }
  double height_mm() const { return x_mm[1] - x_mm[0]; }
  // The paper's height under the robot-frame point (x, y).
  double z_at(double x, double y) const {
    return z_mm + slope_x * (x - 0.5 * (x_mm[0] + x_mm[1])) + slope_y * (y - 0.5 * (y_mm[0] + y_mm[1]));
  }
  bool tilted() const { return slope_x != 0.0 || slope_y != 0.0; }
  // The lowest and highest paper height over the rectangle.
  double z_min() const { return z_mm - 0.5 * (std::abs(slope_x) * height_mm() + std::abs(slope_y) * width_mm()); }
  double z_max() const { return z_mm + 0.5 * (std::abs(slope_x) * height_mm() + std::abs(slope_y) * width_mm()); }
};

// Where a limit's value comes from: the vendor's document, a measurement, or the user's own calibration
// of their arm (`aisketch calibrate`). Only a calibration may go past what the vendor documents.
enum class LimitSource { Document, Measurement, Calibration };
const std::vector<std::string>& limit_source_names();
LimitSource parse_limit_source(const std::string& name);
const std::string& limit_source_name(LimitSource s);

struct SourcedLimit {
  double value = 0.0;
  LimitSource source = LimitSource::Document;
  std::string reference;  // which document, measurement or calibration
};

// Firmware 4.x's G0 acceleration and the caps on pen-down motion, in firmware units (80°) per s².
// `M204 A` and `$N=` save to the board's EEPROM (an erase/write cycle of each changed byte, about
// 3.4 ms with interrupts off), so a drawing sends at most one, at its start, and none when the board
// is known to hold the value already.
struct FirmwareSettings {
  static constexpr double kDocumentedMaxG0Accel = firmware::kDocumentedMaxG0Accel;
  SourcedLimit g0_accel{kDocumentedMaxG0Accel, LimitSource::Document,
                        "uArm Swift Pro Protocol V4.2.0 (SwiftProForArduino doc/), M204: A=0~5"};
  // A pen-down G0 runs only where no joint then accelerates harder than these (a user's calibration may
  // set them lower than the G0 acceleration). By default the documented range, which a G0 gives every
  // joint; holding the base to 1.3 (firmware 4.10's cap on a G1's base) costs time
  // on the arm (docs/benchmarks.md, "Within the documented limits").
  SourcedLimit pen_down_base_accel{kDocumentedMaxG0Accel, LimitSource::Document,
                                   "uArm Swift Pro Protocol V4.2.0, M204: A=0~5"};
  SourcedLimit pen_down_arm_accel{kDocumentedMaxG0Accel, LimitSource::Document,
                                  "uArm Swift Pro Protocol V4.2.0, M204: A=0~5"};
  // The G0 acceleration the board's EEPROM holds, when known (calibrate records the one it saved);
  // a fresh board holds 10 (defaults_generic.h).
  std::optional<double> board_g0_accel;
  static constexpr double kFreshBoardG0Accel = firmware::kFreshBoardG0Accel;
  double board_g0_accel_or_fresh() const { return board_g0_accel.value_or(kFreshBoardG0Accel); }
  // Whether a drawing must save g0_accel first.
  bool needs_save() const { return !board_g0_accel || *board_g0_accel != g0_accel.value; }
};

// Things in the workcell the arm and pen must not touch (an ink pot, paper clamps), robot frame, mm.
struct Obstacle {
  enum class Shape { Box, Cylinder };
  std::string name;
  Shape shape = Shape::Box;
  Vec3 min_mm{0, 0, 0}, max_mm{0, 0, 0};  // box corners; for a cylinder, its bounding box
  Vec2 centre_mm{0, 0};                   // cylinder axis (vertical)
  double radius_mm = 0.0;
};

// The G-code a profile's arm takes: UarmSwiftPro4 "uarm_swift_pro_4" (numbered G1 with F in joint
// units; the only dialect with a firmware model), UarmSwiftPro3 "uarm_swift_pro_3" (numbered G0 with F
// in mm/min) and Grbl "grbl" (plain G0/G1 in paper millimetres, pen by Z or M3/M5). Compared only as
// the enum; the name is parsed once, when the profile is read.
enum class GcodeDialect { UarmSwiftPro4, UarmSwiftPro3, Grbl };
const std::vector<std::string>& gcode_dialect_names();
GcodeDialect parse_gcode_dialect(const std::string& name);  // std::invalid_argument naming the choices
const std::string& gcode_dialect_name(GcodeDialect d);

struct GcodeSettings {
  GcodeDialect dialect = GcodeDialect::UarmSwiftPro4;
  std::string pen_command = "z";  // grbl only: "z" (Z moves) or "m3m5" (servo: M3 S<down>, M5)
  int servo_down = 30;            // grbl m3m5: the M3 S value that puts the pen down
  int work_mode = 3;              // M2400 S<mode>: the pen holder
  double max_feedrate = 100.0;    // G1 F ceiling of firmware 4.x
  double joint_unit_deg = 80.0;   // one firmware speed unit in degrees
  int max_line_chars = 49;        // without spaces
};

struct RobotProfile {
  std::string name, model, firmware;
  ArmGeometry geometry;
  JointLimits limits;
  PaperArea paper;
  double pen_lift_mm = 5.0;
  double pen_width_mm = 1.2;
  double pen_clearance_mm = 1.0;  // height the pen must reach before it may move sideways
  Vec3 home_mm{200.0, 0.0, 60.0};
  MotionLimits motion;
  GcodeSettings gcode;
  FirmwareSettings firmware_settings;  // firmware 4.x (the "firmware_settings" object; defaults elsewhere)
  std::vector<Obstacle> obstacles;
  double link_radius_mm = 12.0;  // collision capsules of the lower and upper arm and the tool head
  double pen_radius_mm = 4.0;    // and of the pen
};

// Validates every field; a ConfigError names the first bad one ("geometry.lower_arm_mm is missing").
// load_robot_profile also checks the workcell: the whole paper within reach, no obstacle on it.
RobotProfile robot_profile_from_json(const nlohmann::json& j);
RobotProfile load_robot_profile(const std::string& path);

}  // namespace aisketch
