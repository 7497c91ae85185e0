// Time-optimal pen-down motion: corners blended within a deviation, then a TOPP-RA pass along each
// stroke under joint speed and acceleration limits and the drawing-speed cap. Pen-up moves between
// strokes overlap the lift and drop with the sideways move, exactly as the ordering's move cost
// counts them; the first approach and the return home stay sequential trapezoids.
#pragma once

#include "core/input_limits.hpp"
#include "core/path_tolerance.hpp"
#include "core/plan.hpp"
#include "core/progress.hpp"
#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct OptimalTimingOptions {
  double max_corner_deviation_mm =
      kDefaultPathToleranceMm;    // the drawn path's allowance; corners get their share (core/path_tolerance.hpp)
  double grid_mm = 0.5;           // phase-plane grid spacing along each stroke
  double sample_period_s = 0.02;  // pen-up sample spacing
  double speed_margin = 0.98;     // plan against these shares of the joint limits, so that the
  double accel_margin = 0.8;
  bool overlap_lifts = true;  // lift and drop run during the sideways move (PenUpTimeCost's model)
                              // motion between grid points stays inside the real ones
  std::size_t max_samples = kInputLimits.max_plan_samples;  // LimitError past this many samples
  StageProgress progress;                                   // strokes timed out of the plan's
};

// Throws std::invalid_argument when a stroke leaves the arm's reach, LimitError when the trajectory
// grows past options.max_samples.
Trajectory time_plan_optimal(const Plan& plan, const RobotProfile& profile, const OptimalTimingOptions& options = {});

}  // namespace aisketch
