// Reads G-code back: commands with their words, and the tool path a file describes in the robot frame
// for each dialect the project writes. Used by the round-trip tests and the firmware time estimator.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct GcodeCommand {
  int line_no = 0;   // 1-based line of the file
  int id = -1;       // the "#n" number of uArm lines, -1 when absent
  std::string code;  // "G0", "G1", "M2400", "M204", "M3", "M5", "G21", "G90", …
  std::map<char, double> words;
  bool has(char w) const { return words.count(w) != 0; }
};

// A line without its comments (";" to the end of line, "(…)").
std::string strip_gcode_comments(const std::string& line);

// Comments (";" to the end of line, "(…)") are skipped. Throws std::invalid_argument naming the line of
// a malformed word.
std::vector<GcodeCommand> parse_gcode(const std::string& text);

struct ToolpathPoint {
  Vec3 tool_mm;  // robot frame
  bool pen_down = false;
  bool rapid = false;  // G0 (for uarm_swift_pro_3, whose every move is G0, false)
  double feed = 0.0;   // F in the dialect's unit
  int line_no = 0;
};

// The points each motion line moves to, in order, for the profile's dialect.
std::vector<ToolpathPoint> gcode_toolpath(const std::string& text, const RobotProfile& profile);

}  // namespace aisketch
