// A lower bound on the time firmware 4.10 takes to draw a plan's strokes in any order and direction,
// as the file cuts them into lines, at any feeds. Seconds; report.json's time_s.on_arm_lower_bound.
// The file's blocks split into pen-down blocks (drawing lines) and pen-up blocks (every other motion);
// each part is bounded apart and the two add up, since a block's time depends only on its own ramp.
// - Pen down: every drawing block at the fastest the firmware's planner allows it, block by block:
//   Grbl's reverse and forward passes over each stroke's blocks with unlimited look-ahead, entered and
//   left at the highest speed Grbl's junction limit allows between the stroke's end block and the drop
//   or lift there (the same angle in either direction), every line at the highest F and acceleration
//   its kind allows (G1: F 100, 0.5 + 0.045·100 units/s² per joint, the base 1.3; G0: the file's
//   M204 A), and no joint faster than the speed at which its line carries the tool at the drawing cap
//   (the line's joint travel per tool millimetre, as the estimator reads the tool's speed). The passes
//   give the pointwise highest speed any run of these blocks can reach, so each block's time is a
//   bound whatever runs before or after it.
// - Pen up: the ordering bound (solvers/order_bound.hpp: Held–Karp over the strokes' ends) under the
//   exact cost of a lift, hop and drop as the board runs them (robot/firmware/firmware_pen_up_cost.hpp: three
//   G0 blocks at the F ceiling, the lift from clearance height, the lowest a hop crosses), entered at
//   the highest speed the board can carry out of the stroke into the lift (Grbl's junction limit between
//   the stroke's end block and the lift) and left likewise into the next stroke, and never faster than
//   the travel speed cap carries the tool; from and to home at rest. A stroke end the file does not
//   draw (another start vertex of a closed stroke) is entered at the F ceiling.
// Left out, each only adding time: the 17-block look-ahead, the board's CPU, the setting save, hops
// above clearance height, and junctions short of their limit.
#pragma once

#include <string>

#include "core/plan.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct FirmwareTimeBound {
  double pen_down_mm = 0;  // the drawing blocks' chords
  double pen_down_s = 0, pen_up_s = 0;
  std::string pen_up_method;  // which ordering bound gave pen_up_s
  // The plan's own order under the pen-up part's move cost: pen_up_s ≤ this, and the gap between them
  // is what any other order could win at most by the bound's reckoning.
  double pen_up_order_s = 0;
  int drawn_runs = 0;    // pen-down runs in the file
  int ends_matched = 0;  // stroke ends of the plan found among the file's run ends
  double total_s() const { return pen_down_s + pen_up_s; }
};

struct TimeBoundOptions {
  double time_limit_ms = 200.0;  // for the subgradient ascent of the pen-up part
};

// gcode: the 4.x file written for the plan. Throws std::invalid_argument for another dialect.
FirmwareTimeBound firmware_time_bound(const Plan& plan, const std::string& gcode, const RobotProfile& profile,
                                      const TimeBoundOptions& options = {});

}  // namespace aisketch
