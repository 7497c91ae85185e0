#include "solvers/move_cost.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

double rest_to_rest_seconds(double d, double v, double a) {
  if (d <= 0) return 0.0;
  if (d <= v * v / a) return 2.0 * std::sqrt(d / a);
  return d / v + v / a;
}

PenUpTimeCost::PenUpTimeCost(const RobotProfile& p, bool joint_limits, bool overlap)
    : v_(p.motion.travel_speed_mm_s.value),
      acc_(p.motion.cartesian_accel_mm_s2.value),
      jv_(p.motion.joint_speed_deg_s.value),
      ja_(p.motion.joint_accel_deg_s2.value),
      lift_drop_s_(2.0 * rest_to_rest_seconds(p.pen_lift_mm, p.motion.travel_speed_mm_s.value, p.motion.cartesian_accel_mm_s2.value)),
      clear_s_(std::sqrt(2.0 * p.pen_clearance_mm / p.motion.cartesian_accel_mm_s2.value)),
      joints_(joint_limits),
      overlap_(overlap),
      cell_(p),
      kin_(p) {}

double PenUpTimeCost::cartesian_s(double d) const { return rest_to_rest_seconds(d, v_, acc_); }

double PenUpTimeCost::joint_seconds(const Vec3& a, const Vec3& b) const {
  const auto qa = kin_.inverse(a), qb = kin_.inverse(b);
  if (!qa || !qb) return 0.0;  // unreachable points are the limit checker's to report
  const double dq = std::max({std::abs(qa->base - qb->base), std::abs(qa->lower - qb->lower), std::abs(qa->upper - qb->upper)});
  return rest_to_rest_seconds(dq, jv_, ja_);
}

double PenUpTimeCost::joint_s(const Vec2& a, const Vec2& b) const {
  const double lift = cell_.pen_up_z() - cell_.pen_down_z();
  return joint_seconds(cell_.paper_to_robot(a, lift), cell_.paper_to_robot(b, lift));
}

double PenUpTimeCost::transit_seconds(const Vec2& a, const Vec2& b) const {
  const double cart = cartesian_s((a - b).norm());
  return joints_ ? std::max(cart, joint_s(a, b)) : cart;
}

double PenUpTimeCost::vertical_s(const Vec2& p) const {
  const double cart = 0.5 * lift_drop_s_;
  if (!joints_) return cart;
  return std::max(cart, joint_seconds(cell_.paper_to_robot(p), cell_.paper_to_robot(p, cell_.pen_up_z() - cell_.pen_down_z())));
}

PenUpMoveTiming PenUpTimeCost::move_timing(const Vec2& a, const Vec2& b) const {
  PenUpMoveTiming m;
  m.lift_s = vertical_s(a);
  m.drop_s = vertical_s(b);
  // A slower lift is the Cartesian one stretched in time: the clearance height comes later alike.
  m.clear_up_s = clear_s_ * m.lift_s / (0.5 * lift_drop_s_);
  m.clear_down_s = clear_s_ * m.drop_s / (0.5 * lift_drop_s_);
  m.transit_s = transit_seconds(a, b);
  m.total_s = std::max(m.lift_s + m.drop_s, m.clear_up_s + m.transit_s + m.clear_down_s);
  m.sideways_start_s = m.clear_up_s + 0.5 * (m.total_s - m.clear_up_s - m.transit_s - m.clear_down_s);
  return m;
}

double PenUpTimeCost::operator()(const Vec2& a, const Vec2& b) const {
  return overlap_ ? move_timing(a, b).total_s : combine(transit_seconds(a, b));
}

}  // namespace aisketch
