// Checks a whole program the way firmware 4.10 will take it, before the arm moves: each line fits
// the board's command slot (50 characters without spaces, "#n" included, as the emulator counts) and
// line buffer (80), and
// the firmware's own interpreter accepts every line and reaches every target from the power-up pose.
// A file that passes cannot be stopped half-drawn by an E20, E21 or E22 the host could have foreseen.
#pragma once

#include <optional>
#include <string>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "robot/gcode/gcode_program.hpp"

namespace aisketch {

struct GcodeRefusal {
  std::size_t index = 0;  // into program.lines
  std::string code;       // "E20", "E21", "E22", "E27", or "length" for a line too long
  std::string why;
  bool out_of_reach() const { return code == "E22"; }
  std::string describe(const GcodeProgram& program) const;
};

std::optional<GcodeRefusal> precheck_program(const GcodeProgram& program, const RobotProfile& profile);

// The planner pieces firmware 4.10 would cut the text's moves into (a G1 max(10, ⌊length·30/F⌋), a G0
// one), from the commanded positions alone: cheap enough to run before the firmware model, so that a
// file the model would take minutes over (long lines at a tiny F) is refused first. Throws
// std::invalid_argument on a malformed line.
std::size_t count_firmware_pieces(const std::string& text, const Vec3& start_mm);

}  // namespace aisketch
