#include "kinematics/trajectory_limits.hpp"

#include <limits>

namespace aisketch {

std::vector<LimitIssue> solve_joint_angles(Trajectory& trajectory, const UarmKinematics& kinematics) {
  std::vector<LimitIssue> issues;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    TrajectorySample& s = trajectory.samples[i];
    JointAngles q;
    const LimitViolation v = kinematics.solve(s.tool_mm, q);
    if (v == LimitViolation::Unreachable)
      s.joints_deg = {kNaN, kNaN, kNaN};
    else
      s.joints_deg = {q.base, q.lower, q.upper};
    if (v != LimitViolation::None) issues.push_back({i, s.t, s.tool_mm, v});
  }
  return issues;
}

}  // namespace aisketch
