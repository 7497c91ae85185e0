// Writes a trajectory in the profile's G-code dialect (uarm_swift_pro_4, uarm_swift_pro_3, grbl).
#pragma once

#include <string>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

std::string trajectory_to_gcode(const Trajectory& trajectory, const RobotProfile& profile);

}  // namespace aisketch
