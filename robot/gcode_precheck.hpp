// Checks a whole program the way firmware 4.10 will take it, before the arm moves: each line fits
// the board's command slot (50 characters without spaces, "#n" included, as the emulator counts) and
// line buffer (80), and
// the firmware's own interpreter accepts every line and reaches every target from the power-up pose.
// A file that passes cannot be stopped half-drawn by an E20, E21 or E22 the host could have foreseen.
#pragma once

#include <optional>
#include <string>

#include "kinematics/robot_profile.hpp"
#include "robot/uarm_driver.hpp"

namespace aisketch {

struct GcodeRefusal {
  std::size_t index = 0;      // into program.lines
  std::string code;           // "E20", "E21", "E22", "E27", or "length" for a line too long
  std::string why;
  bool out_of_reach() const { return code == "E22"; }
  std::string describe(const GcodeProgram& program) const;
};

std::optional<GcodeRefusal> precheck_program(const GcodeProgram& program, const RobotProfile& profile);

}  // namespace aisketch
