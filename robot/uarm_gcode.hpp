// uArm Swift Pro firmware 4.x G-code: `#<id> G1 X.. Y.. Z.. F..` per trajectory waypoint, with F from
// the peak joint speed the trajectory asks for on that segment.
#pragma once

#include <string>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

// Throws std::runtime_error when a line would exceed the firmware's line length.
std::string trajectory_to_uarm_gcode(const Trajectory& trajectory, const RobotProfile& profile);

}  // namespace aisketch
