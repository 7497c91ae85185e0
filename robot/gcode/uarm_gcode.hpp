// uArm G-code. Firmware 4.x: `#<id> G1 X Y Z F` lines through the trajectory's waypoints, straight
// runs merged within the writer's share of the trajectory's path tolerance (core/path_tolerance.hpp), each F the highest at which firmware 4.10 keeps the tool under the
// profile's drawing or travel speed (robot/firmware/firmware_feeds.hpp), `M2400` pen mode first. Moves whose
// joint-space path stays safe (pen up) or straight and within the pen-down joint accelerations (pen
// down) are `G0` instead (robot/firmware/rapid_moves.hpp), all at the profile's one G0 acceleration: its
// `M204 A` (firmware 4.10 parses only that form, E21 for P, R or T) is a setting save to the board's
// EEPROM, so it is written once, before the first move, and not at all where the profile records that
// the board holds it (firmware_settings.board_g0_accel). Every G1 sets its own acceleration from F.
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
