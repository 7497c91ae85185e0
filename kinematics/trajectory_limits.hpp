// Fills the joint angles of a trajectory through IK and reports every sample that leaves the joint limits.
#pragma once

#include <cstddef>
#include <vector>

#include "core/trajectory.hpp"
#include "kinematics/uarm_kinematics.hpp"

namespace aisketch {

struct LimitIssue {
  std::size_t sample = 0;
  double t = 0.0;
  Vec3 tool_mm{0.0, 0.0, 0.0};
  LimitViolation violation = LimitViolation::None;
};

// Samples whose IK fails keep NaN joint angles.
std::vector<LimitIssue> solve_joint_angles(Trajectory& trajectory, const UarmKinematics& kinematics);

}  // namespace aisketch
