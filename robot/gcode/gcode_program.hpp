// One G-code file as the driver streams it: its command lines renumbered "#1", "#2", … and, for each,
// the tool position after it and the firmware model's timeline (seconds of the arm's time, with the
// board's CPU): when the board takes the line and when its motion has run. Read by the driver, the
// precheck and the send command.
#pragma once

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

// One G-code file as the driver streams it: its numbered command lines in order.
struct GcodeProgram {
  std::vector<std::string> lines;  // "#n …", numbered 1, 2, … by the stream whatever the file's "#n"
  std::vector<int> ids;
  std::vector<bool> motion;     // G0/G1
  std::vector<Vec3> target;     // tool position after each line
  std::vector<double> seconds;  // firmware-model time of each line
  std::vector<double> ready_s;  // model time (from the file's start) when the board has taken it
  std::vector<double> done_s;   // model time when its motion has run
  // Throws std::invalid_argument naming a malformed line.
  static GcodeProgram parse(const std::string& text, const RobotProfile& profile);
};

}  // namespace aisketch
