// uArm G-code. Firmware 4.x: `#<id> G1 X Y Z F` lines through the trajectory's waypoints, straight
// runs merged within 0.05 mm, each F the highest at which firmware 4.10 keeps the tool under the
// profile's drawing or travel speed (robot/firmware_feeds.hpp), `M2400` pen mode first. Pen-up
// moves whose joint-space path stays safe are `G0` instead (robot/rapid_moves.hpp), at the
// board's stored G0 acceleration. No M204: firmware 4.10 parses only `M204 A` (E21
// for anything else), which sets the G0 acceleration alone; every G1 sets its own from F.
// Firmware 3.x (and the Metal): `#<id> G0 X Y Z F` with F the segment's peak tool speed in mm/min.
#pragma once

#include <string>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

// Throws std::runtime_error when a line would exceed the firmware's line length.
std::string trajectory_to_uarm_gcode(const Trajectory& trajectory, const RobotProfile& profile);
std::string trajectory_to_uarm3_gcode(const Trajectory& trajectory, const RobotProfile& profile);

}  // namespace aisketch
