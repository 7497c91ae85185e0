#include "solvers/trapezoid_timing.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/workcell.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "solvers/move_cost.hpp"
#include "solvers/trapezoid_profile.hpp"

namespace aisketch {

namespace {

class TrajectoryBuilder {
 public:
  TrajectoryBuilder(const RobotProfile& p, double period) : profile_(p), period_(period), kin_(p) {}

  void start(const Vec3& at) {
    TrajectorySample s;
    s.tool_mm = at;
    s.waypoint = true;
    traj_.samples.push_back(s);
  }

  void line_to(const Vec3& target, double max_speed, MotionPhase phase) {
    const TrajectorySample& last = traj_.samples.back();
    const Vec3 from = last.tool_mm;
    const double t0 = last.t;
    const double length = (target - from).norm();
    if (length < 1e-9) return;
    const TrapezoidProfile profile(length, max_speed, profile_.motion.cartesian_accel_mm_s2.value);
    // Pen-up moves also wait for the slowest joint (the ordering's move cost counts the same time).
    const double T_cart = profile.duration();
    const double T = phase == MotionPhase::Travel ? std::max(T_cart, joint_seconds(from, target)) : T_cart;
    const int n = std::max(1, int(std::ceil(T / period_ - 1e-9)));
    for (int k = 1; k <= n; ++k) {
      const double t = T * k / n;
      TrajectorySample s;
      s.t = t0 + t;
      s.tool_mm = k == n ? target : Vec3(from + (target - from) * (profile.position(t * T_cart / T) / length));
      s.phase = phase;
      s.pen_down = phase == MotionPhase::Draw || (phase == MotionPhase::Drop && k == n);
      s.waypoint = k == n;
      traj_.samples.push_back(s);
    }
  }

  Trajectory take() { return std::move(traj_); }

 private:
  double joint_seconds(const Vec3& a, const Vec3& b) const {
    const auto qa = kin_.inverse(a), qb = kin_.inverse(b);
    if (!qa || !qb) return 0.0;
    const double dq = std::max({std::abs(qa->base - qb->base), std::abs(qa->lower - qb->lower), std::abs(qa->upper - qb->upper)});
    return rest_to_rest_seconds(dq, profile_.motion.joint_speed_deg_s.value, profile_.motion.joint_accel_deg_s2.value);
  }

  const RobotProfile& profile_;
  double period_;
  UarmKinematics kin_;
  Trajectory traj_;
};

}  // namespace

Trajectory time_plan_trapezoidal(const Plan& plan, const RobotProfile& profile, const TrapezoidTimingOptions& options) {
  const Workcell cell(profile);
  const double v_draw = profile.motion.draw_speed_mm_s.value, v_travel = profile.motion.travel_speed_mm_s.value;
  TrajectoryBuilder b(profile, options.sample_period_s);
  b.start(cell.home());
  for (const PlanStep& step : plan.steps) {
    const auto pts = plan.drawn_points(step);
    if (pts.empty()) continue;
    b.line_to(cell.paper_to_robot(pts.front(), profile.pen_lift_mm), v_travel, MotionPhase::Travel);
    b.line_to(cell.paper_to_robot(pts.front()), v_travel, MotionPhase::Drop);
    for (std::size_t i = 1; i < pts.size(); ++i) b.line_to(cell.paper_to_robot(pts[i]), v_draw, MotionPhase::Draw);
    b.line_to(cell.paper_to_robot(pts.back(), profile.pen_lift_mm), v_travel, MotionPhase::Lift);
  }
  b.line_to(cell.home(), v_travel, MotionPhase::Travel);
  return b.take();
}

}  // namespace aisketch
