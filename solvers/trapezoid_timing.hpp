// Baseline time parameterization: every straight segment (pen-down, pen-up, lift, drop) is a
// rest-to-rest trapezoid under the profile's Cartesian caps. Joint angles are filled in later.
#pragma once

#include "core/plan.hpp"
#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct TrapezoidTimingOptions {
  double sample_period_s = 0.02;  // samples inside each segment; segment ends are always sampled
};

Trajectory time_plan_trapezoidal(const Plan& plan, const RobotProfile& profile,
                                 const TrapezoidTimingOptions& options = {});

}  // namespace aisketch
