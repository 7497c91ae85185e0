#include "robot/gcode_writer.hpp"

#include <stdexcept>

#include "robot/grbl_gcode.hpp"
#include "robot/uarm_gcode.hpp"

namespace aisketch {

std::string trajectory_to_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const std::string& d = profile.gcode.dialect;
  if (d == "uarm_swift_pro_4") return trajectory_to_uarm_gcode(trajectory, profile);
  if (d == "uarm_swift_pro_3") return trajectory_to_uarm3_gcode(trajectory, profile);
  if (d == "grbl") return trajectory_to_grbl_gcode(trajectory, profile);
  throw std::invalid_argument("unknown G-code dialect '" + d + "'");
}

}  // namespace aisketch
