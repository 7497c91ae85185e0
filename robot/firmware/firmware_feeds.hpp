// The G1 lines firmware 4.10 runs fastest for a trajectory: its waypoints with straight runs merged
// (never across a change between drawing and travel), since every G1 costs the board at least ten
// planner blocks and 50 ms of CPU and its look-ahead covers only about 1.7 short lines; and per line
// the highest F (joint units/min, at most 100) at which the firmware, by its own planner
// (robot/firmware/firmware_time_estimator.hpp), never moves the tool faster than the profile's drawing speed
// (pen down) or travel speed (pen up). A higher F is also a higher acceleration on 4.10, so a short
// line gets an F well above its cap and still stays under it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct FirmwareMove {
  Vec3 to{0, 0, 0};    // robot frame, mm
  bool draw = false;   // the pen is down along the move
  double feed = 0;     // F, joint units/min
  bool rapid = false;  // written as a G0 (robot/firmware/rapid_moves.hpp), else a G1
};

// Waypoints merged where dropping one moves the path by at most tolerance_mm (Douglas–Peucker).
std::vector<FirmwareMove> firmware_moves(const Trajectory& trajectory, double tolerance_mm);

struct FeedTuning {
  int rounds = 0;
  double firmware_s = 0;   // by the firmware model with the board's CPU
  double worst_ratio = 0;  // the highest top tool speed over its cap, over all moves (≤ 1)
};

// Sets every move's F. render(moves) must write them as G-code, one G1 line per move in order.
FeedTuning tune_feeds(std::vector<FirmwareMove>& moves, const RobotProfile& profile,
                      const std::function<std::string(const std::vector<FirmwareMove>&)>& render);

}  // namespace aisketch
