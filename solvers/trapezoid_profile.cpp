#include "solvers/trapezoid_profile.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

TrapezoidProfile::TrapezoidProfile(double length, double max_speed, double max_accel)
    : length_(std::max(0.0, length)), accel_(max_accel) {
  // A triangle when the cap is never reached: peak √(L·a) after √(L/a).
  v_peak_ = std::min(max_speed, std::sqrt(length_ * accel_));
  t_accel_ = v_peak_ > 0 ? v_peak_ / accel_ : 0.0;
  const double d_accel = 0.5 * accel_ * t_accel_ * t_accel_;
  t_cruise_ = v_peak_ > 0 ? std::max(0.0, (length_ - 2.0 * d_accel) / v_peak_) : 0.0;
}

double TrapezoidProfile::position(double t) const {
  if (t <= 0) return 0.0;
  if (t >= duration()) return length_;
  const double d_accel = 0.5 * accel_ * t_accel_ * t_accel_;
  if (t < t_accel_) return 0.5 * accel_ * t * t;
  if (t < t_accel_ + t_cruise_) return d_accel + v_peak_ * (t - t_accel_);
  const double td = duration() - t;
  return std::clamp(length_ - 0.5 * accel_ * td * td, 0.0, length_);
}

}  // namespace aisketch
