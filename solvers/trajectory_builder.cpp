#include "solvers/trajectory_builder.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "solvers/move_cost.hpp"
#include "solvers/trapezoid_profile.hpp"

namespace aisketch {

TrajectoryBuilder::TrajectoryBuilder(const RobotProfile& p, double period)
    : profile_(p), period_(period), kin_(p), cell_(p), move_cost_(p) {}

void TrajectoryBuilder::start(const Vec3& at) {
  TrajectorySample s;
  s.tool_mm = at;
  s.waypoint = true;
  traj_.samples.push_back(s);
}

void TrajectoryBuilder::line_to(const Vec3& target, double max_speed, MotionPhase phase) {
  const TrajectorySample last = traj_.samples.back();
  const Vec3 from = last.tool_mm;
  const double length = (target - from).norm();
  if (length < 1e-9) return;
  const TrapezoidProfile profile(length, max_speed, profile_.motion.cartesian_accel_mm_s2.value);
  // Pen-up moves also wait for the slowest joint (the ordering's move cost counts the same time).
  const double T_cart = profile.duration();
  double T = phase == MotionPhase::Travel ? std::max(T_cart, move_cost_.joint_seconds(from, target)) : T_cart;
  // A straight Cartesian line is not a straight joint motion: stretch the time until the sampled
  // joint speeds and accelerations stay within the caps (speeds scale with 1/k, accelerations 1/k²).
  std::vector<TrajectorySample> seg;
  for (int attempt = 0; attempt < 4; ++attempt) {
    seg.clear();
    const int n = std::max(1, int(std::ceil(T / period_ - 1e-9)));
    for (int k = 1; k <= n; ++k) {
      const double t = T * k / n;
      TrajectorySample s;
      s.t = last.t + t;
      s.tool_mm = k == n ? target : Vec3(from + (target - from) * (profile.position(t * T_cart / T) / length));
      s.phase = phase;
      s.pen_down = phase == MotionPhase::Draw || (phase == MotionPhase::Drop && k == n);
      s.waypoint = k == n;
      seg.push_back(s);
    }
    const double ratio = joint_limit_ratio(last, seg, 0.98);
    if (ratio <= 1.0) break;
    T *= std::max(std::sqrt(ratio), 1.0) * 1.02;
  }
  traj_.samples.insert(traj_.samples.end(), seg.begin(), seg.end());
}

double TrajectoryBuilder::joint_limit_ratio(const TrajectorySample& before, const std::vector<TrajectorySample>& seg,
                                            double margin) const {
  const double vmax = margin * profile_.motion.joint_speed_deg_s.value,
               amax = margin * profile_.motion.joint_accel_deg_s2.value;
  std::optional<JointAngles> prev = kin_.inverse(before.tool_mm);
  if (!prev) return 0.0;
  double prev_t = before.t, ratio = 0.0;
  Eigen::Vector3d prev_w = Eigen::Vector3d::Zero();
  double prev_dt = 0;
  for (std::size_t i = 0; i <= seg.size(); ++i) {
    // One extra step at rest after the end, so stopping counts as well.
    const bool tail = i == seg.size();
    const auto q = tail ? prev : kin_.inverse(seg[i].tool_mm);
    if (!q) return 0.0;
    const double t = tail ? prev_t + std::max(prev_dt, 1e-3) : seg[i].t;
    const double dt = t - prev_t;
    const Eigen::Vector3d w =
        Eigen::Vector3d(q->base - prev->base, q->lower - prev->lower, q->upper - prev->upper) / dt;
    ratio = std::max(ratio, w.cwiseAbs().maxCoeff() / vmax);
    if (i > 0 || before.t > 0)
      ratio = std::max(ratio, std::sqrt((w - prev_w).cwiseAbs().maxCoeff() / (0.5 * (dt + (i ? prev_dt : dt))) / amax));
    prev_w = w;
    prev_dt = dt;
    prev = q;
    prev_t = t;
  }
  return ratio * ratio;  // in acceleration terms: the time factor is its square root
}

void TrajectoryBuilder::pen_up_move(const Vec3& to) {
  const double lift_mm = profile_.pen_lift_mm, max_speed = profile_.motion.travel_speed_mm_s.value;
  const TrajectorySample last = traj_.samples.back();
  const Vec3 from = last.tool_mm;
  const double a = profile_.motion.cartesian_accel_mm_s2.value;
  const TrapezoidProfile z_up(lift_mm, max_speed, a);
  const double t_z = z_up.duration();
  const PenUpMoveTiming m = move_cost_.move_timing(cell_.robot_to_paper(from), cell_.robot_to_paper(to));
  const double d = (to - from).head<2>().norm();
  const TrapezoidProfile xy(d, max_speed, a);
  const double t_xy = m.transit_s, T = m.total_s, x0 = m.sideways_start_s;  // sideways in [x0, x0 + t_xy]
  const double t_lift = m.lift_s, t_drop = m.drop_s;
  // The motion as a function of its own clock τ ∈ [0, T]; `stretch` slows it down uniformly when the
  // combined lift and sideways accelerations would ask too much of a joint (speeds scale with 1/k,
  // accelerations with 1/k², the path stays the same).
  auto generate = [&](double stretch) {
    const int n = std::max(2, int(std::ceil(T * stretch / period_ - 1e-9)));
    std::vector<double> taus;
    for (int k = 1; k <= n; ++k) taus.push_back(T * k / n);
    // Exact samples where the sideways motion starts and stops, so no sampled segment moves sideways
    // below the clearance height.
    for (double edge : {x0, x0 + t_xy})
      if (edge > 1e-12 && edge < T - 1e-12) taus.push_back(edge);
    std::sort(taus.begin(), taus.end());
    taus.erase(std::unique(taus.begin(), taus.end(), [](double p, double q) { return std::abs(p - q) < 1e-12; }),
               taus.end());
    std::vector<TrajectorySample> seg;
    for (std::size_t k = 0; k < taus.size(); ++k) {
      const double tau = taus[k];
      const bool end = k + 1 == taus.size();
      double z = lift_mm;
      if (tau < t_lift)
        z = z_up.position(tau * t_z / t_lift);
      else if (tau > T - t_drop)
        z = lift_mm - z_up.position((tau - (T - t_drop)) * t_z / t_drop);
      const double tx = std::clamp(tau - x0, 0.0, t_xy);
      const double frac = d > 0 ? xy.position(tx * xy.duration() / t_xy) / d : 1.0;
      TrajectorySample s;
      s.t = last.t + tau * stretch;
      s.tool_mm = end ? to : Vec3(from + (to - from) * frac);
      // Heights from the paper under the tool: on a tilted paper it changes linearly along the move.
      if (!end) s.tool_mm.z() = from.z() + (to.z() - from.z()) * frac + z;
      const bool sideways = tau > x0 + 1e-12 && tau - x0 <= t_xy + 1e-12 && d > 0;
      s.phase = sideways ? MotionPhase::Travel : (tau < 0.5 * T ? MotionPhase::Lift : MotionPhase::Drop);
      s.pen_down = end;
      s.waypoint = end || std::abs(tau - x0) < 1e-12 || std::abs(tau - x0 - t_xy) < 1e-12;
      seg.push_back(s);
    }
    return seg;
  };
  double stretch = 1.0;
  std::vector<TrajectorySample> seg = generate(stretch);
  for (int attempt = 0; attempt < 4; ++attempt) {
    const double ratio = joint_limit_ratio(last, seg);
    if (ratio <= 1.0) break;
    stretch *= std::sqrt(ratio) * 1.02;
    seg = generate(stretch);
  }
  traj_.samples.insert(traj_.samples.end(), seg.begin(), seg.end());
}

void TrajectoryBuilder::routed_move(const std::vector<Vec3>& via, const Vec3& to, bool lift) {
  const double v = profile_.motion.travel_speed_mm_s.value, lift_mm = profile_.pen_lift_mm;
  if (lift) line_to(position() + Vec3(0, 0, lift_mm), v, MotionPhase::Lift);
  for (const Vec3& p : via) line_to(cell_.paper_to_robot(p.head<2>(), p.z()), v, MotionPhase::Travel);
  const bool on_paper = cell_.height_above_paper(to) <= 1e-9;
  if (!on_paper) {
    line_to(to, v, MotionPhase::Travel);
    return;
  }
  line_to(to + Vec3(0, 0, lift_mm), v, MotionPhase::Travel);
  line_to(to, v, MotionPhase::Drop);
}

void TrajectoryBuilder::timed_path(const std::vector<Vec3>& points, const std::vector<double>& times,
                                   const std::vector<char>& knots, MotionPhase phase) {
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
