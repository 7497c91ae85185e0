// Pen-up moves around obstacles: each move is checked with FCL as the timing stage will run it (lift,
// transit at lift height, drop); a blocked one is planned with OMPL (RRT-Connect in joint space, then
// shortcutting) and stored as via points of the plan.
#pragma once

#include "core/plan.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct RouterOptions {
  double time_limit_s = 1.0;  // OMPL's budget per blocked move
  double check_step_mm = 1.0;
  uint32_t seed = 1;
};

struct RouterStats {
  int checked = 0, blocked = 0;
  double planning_ms = 0.0;
};

// Throws InputError naming the two strokes (or home) when no collision-free move is found in time.
RouterStats route_pen_up_moves(Plan& plan, const RobotProfile& profile, const RouterOptions& options = {});

}  // namespace aisketch
