// A lower bound on the time firmware 4.10 takes to draw a plan, whatever G-code carries it, as long
// as the G-code keeps the profile's caps (the 4.x writer does: robot/firmware_feeds.hpp). Seconds.
// - Pen down: every millimetre the file draws at the drawing speed cap.
// - Pen up: the ordering bound (solvers/order_bound.hpp) over the plan's strokes, where a move between
//   two paper points d mm apart takes at least the shortest path that rises to clearance height and
//   comes back, √(d² + (2·clearance)²), at the travel speed cap.
// Acceleration, the 17-block look-ahead and the board's CPU are left out: at a junction the firmware
// turns without stopping, so no rest-to-rest term holds for every file. The bound is therefore loose
// where strokes curve tightly or moves are short; bench_firmware reports each part's gap apart.
#pragma once

#include <string>

#include "core/plan.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct FirmwareTimeBound {
  double pen_down_mm = 0;
  double pen_down_s = 0, pen_up_s = 0;
  std::string pen_up_method;  // which ordering bound gave pen_up_s
  double total_s() const { return pen_down_s + pen_up_s; }
};

// gcode: the 4.x file written for the plan (its pen-down length is what is drawn, a little shorter
// than the strokes' where corners are blended). Throws std::invalid_argument on a malformed line.
FirmwareTimeBound firmware_time_bound(const Plan& plan, const std::string& gcode, const RobotProfile& profile);

}  // namespace aisketch
