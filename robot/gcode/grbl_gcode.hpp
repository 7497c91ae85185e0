// Plain GRBL G-code for ordinary pen plotters: paper millimetres (X right, Y up from the drawing's
// bottom-left), G0 for pen-up moves, G1 with F in mm/min while drawing, the pen by Z moves or a servo
// (M3 S<down> / M5).
#pragma once

#include <string>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

std::string trajectory_to_grbl_gcode(const Trajectory& trajectory, const RobotProfile& profile);

}  // namespace aisketch
