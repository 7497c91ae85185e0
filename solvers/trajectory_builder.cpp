#include "solvers/trajectory_builder.hpp"

#include <algorithm>
#include <cmath>

#include "solvers/move_cost.hpp"
#include "solvers/trapezoid_profile.hpp"

namespace aisketch {

TrajectoryBuilder::TrajectoryBuilder(const RobotProfile& p, double period) : profile_(p), period_(period), kin_(p) {}

void TrajectoryBuilder::start(const Vec3& at) {
  TrajectorySample s;
  s.tool_mm = at;
  s.waypoint = true;
  traj_.samples.push_back(s);
}

double TrajectoryBuilder::joint_seconds(const Vec3& a, const Vec3& b) const {
  const auto qa = kin_.inverse(a), qb = kin_.inverse(b);
  if (!qa || !qb) return 0.0;
  const double dq = std::max({std::abs(qa->base - qb->base), std::abs(qa->lower - qb->lower), std::abs(qa->upper - qb->upper)});
  return rest_to_rest_seconds(dq, profile_.motion.joint_speed_deg_s.value, profile_.motion.joint_accel_deg_s2.value);
}

void TrajectoryBuilder::line_to(const Vec3& target, double max_speed, MotionPhase phase) {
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

void TrajectoryBuilder::pen_up_move(const Vec3& to, double lift_mm, double clearance_mm, double max_speed) {
  const TrajectorySample last = traj_.samples.back();
  const Vec3 from = last.tool_mm;
  const double a = profile_.motion.cartesian_accel_mm_s2.value;
  const TrapezoidProfile z_up(lift_mm, max_speed, a);
  const double t_lift = z_up.duration(), t_clear = std::sqrt(2.0 * clearance_mm / a);
  const Vec3 lifted_from = from + Vec3(0, 0, lift_mm), lifted_to = to + Vec3(0, 0, lift_mm);
  const double d = (to - from).head<2>().norm();
  const TrapezoidProfile xy(d, max_speed, a);
  const double t_xy = std::max(xy.duration(), joint_seconds(lifted_from, lifted_to));
  const double T = std::max(2 * t_lift, 2 * t_clear + t_xy);
  const double x0 = std::max(t_clear, 0.5 * (T - t_xy));  // sideways motion runs in [x0, x0 + t_xy]
  const int n = std::max(2, int(std::ceil(T / period_ - 1e-9)));
  for (int k = 1; k <= n; ++k) {
    const double t = T * k / n;
    double z = lift_mm;
    if (t < t_lift) z = z_up.position(t);
    else if (t > T - t_lift) z = lift_mm - z_up.position(t - (T - t_lift));
    const double tx = std::clamp(t - x0, 0.0, t_xy);
    const double frac = d > 0 ? xy.position(tx * xy.duration() / t_xy) / d : 1.0;
    TrajectorySample s;
    s.t = last.t + t;
    s.tool_mm = k == n ? to : Vec3(from + (to - from) * frac);
    if (k != n) s.tool_mm.z() = from.z() + z;
    const bool sideways = t > x0 && t - x0 <= t_xy + 1e-12 && d > 0;
    s.phase = sideways ? MotionPhase::Travel : (t < 0.5 * T ? MotionPhase::Lift : MotionPhase::Drop);
    s.pen_down = k == n;
    s.waypoint = k == n || (t >= x0 && t - T / n < x0) || (t >= x0 + t_xy && t - T / n < x0 + t_xy);
    traj_.samples.push_back(s);
  }
}

void TrajectoryBuilder::timed_path(const std::vector<Vec3>& points, const std::vector<double>& times, const std::vector<char>& knots,
                                   MotionPhase phase) {
  const double t0 = traj_.samples.back().t;
  for (std::size_t i = 1; i < points.size(); ++i) {
    TrajectorySample s;
    s.t = t0 + times[i];
    s.tool_mm = points[i];
    s.phase = phase;
    s.pen_down = phase == MotionPhase::Draw;
    s.waypoint = knots[i] != 0 || i + 1 == points.size();
    if (s.t <= traj_.samples.back().t) s.t = std::nextafter(traj_.samples.back().t, 1e300);
    traj_.samples.push_back(s);
  }
}

}  // namespace aisketch
