#include "robot/gcode/gcode_writer.hpp"

#include <stdexcept>

#include "robot/gcode/grbl_gcode.hpp"
#include "robot/gcode/uarm_gcode.hpp"

namespace aisketch {

std::string trajectory_to_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  switch (profile.gcode.dialect) {
    case GcodeDialect::UarmSwiftPro4: return trajectory_to_uarm_gcode(trajectory, profile);
    case GcodeDialect::UarmSwiftPro3: return trajectory_to_uarm3_gcode(trajectory, profile);
    case GcodeDialect::Grbl: return trajectory_to_grbl_gcode(trajectory, profile);
  }
  throw std::invalid_argument("unknown G-code dialect");
}

}  // namespace aisketch
