// Rest-to-rest motion along a straight segment under a speed cap and an acceleration cap.
#pragma once

namespace aisketch {

class TrapezoidProfile {
 public:
  TrapezoidProfile(double length, double max_speed, double max_accel);

  double duration() const { return 2.0 * t_accel_ + t_cruise_; }
  double peak_speed() const { return v_peak_; }
  double position(double t) const;  // distance travelled after t seconds, clamped to [0, length]

 private:
  double length_, accel_, v_peak_, t_accel_, t_cruise_;
};

}  // namespace aisketch
