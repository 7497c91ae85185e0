// A robot profile: arm geometry, joint limits, workcell and motion caps, loaded from data/robots/*.json.
#pragma once

#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"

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

// The paper as a rectangle of the robot frame (x forward from the base, y to the left, z up).
struct PaperArea {
  std::array<double, 2> x_mm{130.0, 290.0};
  std::array<double, 2> y_mm{-80.0, 80.0};
  double z_mm = 0.0;
  double width_mm() const { return y_mm[1] - y_mm[0]; }
  double height_mm() const { return x_mm[1] - x_mm[0]; }
};

struct GcodeSettings {
  std::string dialect = "uarm_swift_pro_4";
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
};

// Validates every field; a ConfigError names the first bad one ("geometry.lower_arm_mm is missing").
RobotProfile robot_profile_from_json(const nlohmann::json& j);
RobotProfile load_robot_profile(const std::string& path);

}  // namespace aisketch
