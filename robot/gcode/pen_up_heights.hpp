// How high the pen-up moves that firmware 4.x runs cross. The planner overlaps the pen's lift with
// the sideways move and, for a short hop, lifts it all the way to pen.lift_mm on the way; the board
// runs each written line nearly to a stop (a lift, a hop and a drop meet at right angles, and its
// junction deviation is 0.01), so every millimetre of that lift is spent twice. And a hop at exactly
// the clearance height bows below it as a G0, so it went as a G1: ten or more blocks at a quarter of
// the G0's acceleration. The written hop instead crosses at the lowest of a few heights from
// pen.clearance_mm up at which it is a safe G0 (robot/firmware/rapid_moves.hpp); where none is, at the
// clearance height, as a straight G1. Millimetres, robot frame.
#pragma once

#include <vector>

#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware/firmware_feeds.hpp"

namespace aisketch {

// The heights tried above clearance, lowest first (mm).
constexpr double kPenUpHeightSteps[] = {0.0, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0};

// Puts every lift–hop–drop between two drawn points (three moves: up from the paper, across, down
// onto it) at that height. Moves must be at the written precision (0.01 mm); the heights chosen are
// too. Leaves everything alone where the profile has obstacles (pen-up routing plans those moves).
// Returns how many hops it moved.
int place_pen_up_hops(std::vector<FirmwareMove>& moves, const UarmKinematics& arm, const RobotProfile& profile);

}  // namespace aisketch
