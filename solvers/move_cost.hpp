// What a pen-up move from the end of one stroke to the start of the next costs. Ordering minimizes
// it; the same time function is what the timing stage spends on the move.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"

namespace aisketch {

class MoveCost {
 public:
  virtual ~MoveCost() = default;
  // Cost of a pen-up move between two paper points (mm). Symmetric.
  virtual double operator()(const Vec2& from, const Vec2& to) const = 0;
  // A lower bound of operator() that depends on the distance alone and grows with it.
  virtual double lower_bound(double distance_mm) const = 0;
  // The same cost, equal bit for bit, made faster between the given points (their per-point work,
  // such as inverse kinematics, done once); other points cost what they cost here. Null when this
  // cost has nothing to prepare. The result refers to this cost and must not outlive it.
  virtual std::unique_ptr<MoveCost> prepared(const std::vector<Vec2>& points) const;
};

// Straight-line pen-up distance in millimetres (what vpype and other plotter tools minimize).
class DistanceCost final : public MoveCost {
 public:
  double operator()(const Vec2& a, const Vec2& b) const override { return (a - b).norm(); }
  double lower_bound(double d) const override { return d; }
};

// Seconds for a pen-up move between strokes. The transit takes the longer of the Cartesian
// acceleration-limited move (2√(d/a) for short hops, d/v + v/a for long ones) and, with
// joint_limits, the slowest joint's acceleration-limited move between the two poses.
// Sequential: lift + transit + drop. Overlapped (the default): the pen rises to the full lift and
// back while the transit runs once it is clearance_mm above the paper, so the move takes
// max(lift + drop, 2·t_clear + transit). TrajectoryBuilder::pen_up_move executes exactly this.
// The overlapped pen-up move between two pen-down points, as both the cost and the executed
// motion use it. Lift and drop each take the longer of their Cartesian and joint rest-to-rest times.
struct PenUpMoveTiming {
  double lift_s = 0, drop_s = 0;            // the pen's rise at the start, its fall at the end
  double clear_up_s = 0, clear_down_s = 0;  // time from the start / to the end at clearance height
  double transit_s = 0;                     // the sideways move at lift height
  double total_s = 0, sideways_start_s = 0;
};

class PenUpTimeCost final : public MoveCost {
 public:
  // What a move needs of one of its ends: the pen's rise (or fall) there, and the raised pose.
  struct EndPose {
    double vertical_s = 0;
    std::optional<JointAngles> raised;
  };

  explicit PenUpTimeCost(const RobotProfile& profile, bool joint_limits = true, bool overlap = true);
  double operator()(const Vec2& a, const Vec2& b) const override;
  double lower_bound(double d) const override { return combine(cartesian_s(d)); }
  std::unique_ptr<MoveCost> prepared(const std::vector<Vec2>& points) const override;
  EndPose end_pose(const Vec2& p) const;
  // operator() from the two ends' poses.
  double between(const Vec2& a, const EndPose& pa, const Vec2& b, const EndPose& pb) const;
  double lift_and_drop_seconds() const { return lift_drop_s_; }
  double clearance_seconds() const { return clear_s_; }
  double transit_seconds(const Vec2& a, const Vec2& b) const;
  PenUpMoveTiming move_timing(const Vec2& a, const Vec2& b) const;
  // Rest-to-rest time of the joint that moves most between two robot-frame points (0 if unreachable).
  double joint_seconds(const Vec3& a, const Vec3& b) const;
  double combine(double transit) const {
    return overlap_ ? std::max(lift_drop_s_, 2 * clear_s_ + transit) : lift_drop_s_ + transit;
  }

 private:
  double cartesian_s(double d) const;
  std::optional<JointAngles> raised_pose(const Vec2& p) const;  // empty without joint limits, or out of reach
  double transit_between(const Vec2& a, const std::optional<JointAngles>& qa, const Vec2& b,
                         const std::optional<JointAngles>& qb) const;
  PenUpMoveTiming timing_from_poses(const Vec2& a, const EndPose& pa, const Vec2& b, const EndPose& pb) const;
  double v_, acc_, jv_, ja_, lift_drop_s_, clear_s_;
  bool joints_, overlap_;
  Workcell cell_;
  UarmKinematics kin_;
};

// A cost measured in other units: coordinates are multiplied by mm_per_unit before `inner` sees them.
class ScaledCost final : public MoveCost {
 public:
  ScaledCost(const MoveCost& inner, double mm_per_unit) : inner_(inner), s_(mm_per_unit) {}
  double operator()(const Vec2& a, const Vec2& b) const override { return inner_(a * s_, b * s_); }
  double lower_bound(double d) const override { return inner_.lower_bound(d * s_); }
  std::unique_ptr<MoveCost> prepared(const std::vector<Vec2>& points) const override;

 private:
  const MoveCost& inner_;
  double s_;
};

// Rest-to-rest time over a distance under a speed and an acceleration cap.
double rest_to_rest_seconds(double distance, double max_speed, double max_accel);

}  // namespace aisketch
