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

double PenUpTimeCost::joint_s(const Vec2& a, const Vec2& b) const {
  const auto qa = kin_.inverse(cell_.paper_to_robot(a, cell_.pen_up_z() - cell_.pen_down_z()));
  const auto qb = kin_.inverse(cell_.paper_to_robot(b, cell_.pen_up_z() - cell_.pen_down_z()));
  if (!qa || !qb) return 0.0;  // unreachable points are the limit checker's to report
  const double dq = std::max({std::abs(qa->base - qb->base), std::abs(qa->lower - qb->lower), std::abs(qa->upper - qb->upper)});
  return rest_to_rest_seconds(dq, jv_, ja_);
}

double PenUpTimeCost::transit_seconds(const Vec2& a, const Vec2& b) const {
  const double cart = cartesian_s((a - b).norm());
  return joints_ ? std::max(cart, joint_s(a, b)) : cart;
}

double PenUpTimeCost::operator()(const Vec2& a, const Vec2& b) const { return combine(transit_seconds(a, b)); }

}  // namespace aisketch
