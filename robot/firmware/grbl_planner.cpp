#include "robot/firmware/grbl_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace aisketch {

GrblRamp grbl_block_ramp(double L, double v0sq, double v1, double vnsq, double a) {
  GrblRamp r;
  r.v0 = std::sqrt(v0sq);
  r.accel = a;
  const double v0 = r.v0, v1sq = v1 * v1, half_inv_a = 0.5 / a;
  const double intersect = 0.5 * (L + half_inv_a * (v0sq - v1sq));
  if (intersect <= 0.0) {  // acceleration only
    r.v_end = r.v_top = std::sqrt(v0sq + 2.0 * a * L);
    r.d_acc = L;
    return r;
  }
  if (intersect >= L) {  // deceleration only
    r.v_end = std::sqrt(std::max(v0sq - 2.0 * a * L, 0.0));
    r.v_top = v0;
    r.d_dec = L;
    return r;
  }
  double accelerate_until = L, decelerate_after = half_inv_a * (vnsq - v1sq);
  if (decelerate_after < intersect) {  // trapezoid
    r.v_top = std::sqrt(vnsq);
    if (v0sq != vnsq) accelerate_until -= half_inv_a * (vnsq - v0sq);
  } else {  // triangle
    accelerate_until = decelerate_after = intersect;
    r.v_top = std::sqrt(2.0 * a * intersect + v1sq);
  }
  r.v_end = v1;
  r.d_acc = L - accelerate_until;
  r.d_cruise = accelerate_until - decelerate_after;
  r.d_dec = decelerate_after;
  return r;
}

double GrblRamp::minutes() const {
  double t = 0.0;
  if (d_acc > 0) t += 2.0 * d_acc / (v0 + v_top);
  if (d_cruise > 0) t += d_cruise / v_top;
  if (d_dec > 0) t += 2.0 * d_dec / (v_top + v_end);
  return t;
}

double GrblRamp::distance_at(double t) const {
  double d = 0.0;
  const double t_acc = d_acc > 0 ? 2.0 * d_acc / (v0 + v_top) : 0.0;
  if (t <= t_acc) return std::min(d_acc, v0 * t + 0.5 * accel * t * t);
  d += d_acc;
  t -= t_acc;
  const double t_cruise = d_cruise > 0 ? d_cruise / v_top : 0.0;
  if (t <= t_cruise) return d + v_top * t;
  d += std::max(d_cruise, 0.0);
  t -= t_cruise;
  const double t_dec = d_dec > 0 ? 2.0 * d_dec / (v_top + v_end) : 0.0;
  if (t >= t_dec) return d + std::max(d_dec, 0.0);
  return d + std::min(d_dec, v_top * t - 0.5 * accel * t * t);
}

double grbl_block_minutes(double L, double v0sq, double v1, double vnsq, double a, double& vtop) {
  const GrblRamp r = grbl_block_ramp(L, v0sq, v1, vnsq, a);
  vtop = r.v_top;
  return r.minutes();
}

double grbl_junction_sqr(double cos_theta, double accel, double deviation) {
  if (cos_theta > 0.999999) return 0.0;
  const double sin_half = std::sqrt(0.5 * (1.0 - std::max(cos_theta, -0.999999)));
  return std::max(0.0, accel * deviation * sin_half / (1.0 - sin_half));
}

GrblPlanner::GrblPlanner(Settings settings, std::function<void(const ExecutedBlock&)> on_executed)
    : settings_(settings), on_executed_(std::move(on_executed)) {}

bool GrblPlanner::add(const std::array<std::int32_t, 3>& target_steps, double feed,
                      const std::array<double, 3>& axis_accel, int tag, double tool_mm) {
  GrblBlock b;
  b.tag = tag;
  b.tool_mm = tool_mm;
  b.from_steps = position_;
  b.to_steps = target_steps;
  b.accel = 1e38;
  std::array<double, 3> unit{0, 0, 0};
  double length_sqr = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int32_t d = target_steps[std::size_t(i)] - position_[std::size_t(i)];
    b.step_events = std::max(b.step_events, std::uint32_t(std::abs(d)));
    unit[std::size_t(i)] = d / settings_.steps_per_unit;
    length_sqr += unit[std::size_t(i)] * unit[std::size_t(i)];
  }
  if (b.step_events == 0) return false;
  b.length = std::sqrt(length_sqr);
  if (feed < 0) feed = 1e38;
  double cos_theta = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    if (unit[i] == 0) continue;
    unit[i] /= b.length;
    const double inv = std::abs(1.0 / unit[i]);
    feed = std::min(feed, settings_.max_rate[i] * inv);
    b.accel = std::min(b.accel, axis_accel[i] * inv);
    cos_theta -= previous_unit_[i] * unit[i];
  }
  if (empty()) {
    b.entry_sqr = b.max_junction_sqr = 0;
  } else {
    b.max_junction_sqr = grbl_junction_sqr(cos_theta, b.accel, settings_.junction_deviation);
  }
  b.nominal_sqr = feed * feed;
  b.max_entry_sqr = std::min(b.max_junction_sqr, std::min(b.nominal_sqr, previous_nominal_sqr_));
  previous_unit_ = unit;
  previous_nominal_sqr_ = b.nominal_sqr;
  position_ = target_steps;
  ring_[std::size_t(head_)] = b;
  head_ = next_head_;
  next_head_ = next(head_);
  recalculate();
  return true;
}

// Grbl's recalculation: the newest block is planned to stop; the reverse pass raises entry speeds as far
// as deceleration allows, down to the planned pointer; the forward pass lowers them where acceleration
// cannot reach them, moving the planned pointer past blocks that can no longer change.
void GrblPlanner::recalculate() {
  int i = prev(head_);
  if (i == planned_) return;
  GrblBlock* current = &ring_[std::size_t(i)];
  current->entry_sqr = std::min(current->max_entry_sqr, 2 * current->accel * current->length);
  i = prev(i);
  while (i != planned_) {
    const GrblBlock* following = current;
    current = &ring_[std::size_t(i)];
    i = prev(i);
    if (current->entry_sqr != current->max_entry_sqr) {
      current->entry_sqr =
          std::min(current->max_entry_sqr, following->entry_sqr + 2 * current->accel * current->length);
    }
  }
  GrblBlock* following = &ring_[std::size_t(planned_)];
  for (i = next(planned_); i != head_; i = next(i)) {
    current = following;
    following = &ring_[std::size_t(i)];
    if (current->entry_sqr < following->entry_sqr) {
      const double reachable = current->entry_sqr + 2 * current->accel * current->length;
      if (reachable < following->entry_sqr) {
        following->entry_sqr = reachable;
        planned_ = i;
      }
    }
    if (following->entry_sqr == following->max_entry_sqr) planned_ = i;
  }
}

bool GrblPlanner::execute_oldest() {
  if (empty()) return false;
  ExecutedBlock e;
  e.block = ring_[std::size_t(tail_)];
  const int after = next(tail_);
  e.exit_speed = after == head_ ? 0.0 : std::sqrt(ring_[std::size_t(after)].entry_sqr);
  e.seconds = 60.0 * grbl_block_minutes(e.block.length, e.block.entry_sqr, e.exit_speed, e.block.nominal_sqr,
                                        e.block.accel, e.top_speed);
  if (tail_ == planned_) planned_ = after;
  tail_ = after;
  if (on_executed_) on_executed_(e);
  return true;
}

}  // namespace aisketch
