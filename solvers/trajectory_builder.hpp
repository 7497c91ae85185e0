// Appends motions to a trajectory sample by sample: rest-to-rest straight lines (trapezoid under the
// Cartesian caps; pen-up moves also wait for the slowest joint) and pre-timed paths from a solver.
#pragma once

#include <vector>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

class TrajectoryBuilder {
 public:
  TrajectoryBuilder(const RobotProfile& profile, double sample_period_s);

  void start(const Vec3& at);
  void line_to(const Vec3& target, double max_speed, MotionPhase phase);
  // Points with their times from the current end of the trajectory (times[0] = 0 at points[0],
  // which must be where the trajectory is); knots become waypoints.
  void timed_path(const std::vector<Vec3>& points, const std::vector<double>& times, const std::vector<char>& knots,
                  MotionPhase phase);
  // A pen-up move between two pen-down points at paper height z_paper: the pen rises to the full lift
  // and comes back down while the sideways move runs once it is pen.clearance_mm up (PenUpTimeCost's
  // overlapped move), slowed down uniformly where that would exceed a joint's speed or acceleration.
  void pen_up_move(const Vec3& to);  // lift, clearance and speed from the profile, as the cost reads them
  // A detour: lift straight up (when `lift`), straight tool lines through the via points (u, v, height
  // above the paper), then over `to` and, when `to` is on the paper, down onto it.
  void routed_move(const std::vector<Vec3>& via, const Vec3& to, bool lift);
  const Vec3& position() const { return traj_.samples.back().tool_mm; }
  std::size_t sample_count() const { return traj_.samples.size(); }
  Trajectory take() { return std::move(traj_); }

 private:
  // Largest (joint speed / cap)² and joint acceleration / cap over a candidate segment.
  // `margin` < 1 keeps below the caps where segments join at rest and the estimate is approximate.
  double joint_limit_ratio(const TrajectorySample& before, const std::vector<TrajectorySample>& segment,
                           double margin = 1.0) const;
  const RobotProfile& profile_;
  double period_;
  UarmKinematics kin_;
  Workcell cell_;
  PenUpTimeCost move_cost_;  // the overlapped pen-up move's timing, shared with the ordering
  Trajectory traj_;
};

}  // namespace aisketch
