#include "solvers/move_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "solvers/point_table.hpp"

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
      lift_drop_s_(2.0 * rest_to_rest_seconds(p.pen_lift_mm, p.motion.travel_speed_mm_s.value,
                                              p.motion.cartesian_accel_mm_s2.value)),
      clear_s_(std::sqrt(2.0 * p.pen_clearance_mm / p.motion.cartesian_accel_mm_s2.value)),
      joints_(joint_limits),
      overlap_(overlap),
      cell_(p),
      kin_(p) {}

double PenUpTimeCost::cartesian_s(double d) const { return rest_to_rest_seconds(d, v_, acc_); }

namespace {

double joint_move_seconds(const std::optional<JointAngles>& qa, const std::optional<JointAngles>& qb, double jv,
                          double ja) {
  if (!qa || !qb) return 0.0;  // unreachable points are the limit checker's to report
  const double dq =
      std::max({std::abs(qa->base - qb->base), std::abs(qa->lower - qb->lower), std::abs(qa->upper - qb->upper)});
  return rest_to_rest_seconds(dq, jv, ja);
}

// PenUpTimeCost with the end poses of a fixed set of points computed once. A move between two of
// them costs a hash lookup per end instead of six inverse kinematics.
class PreparedPenUpTimeCost final : public MoveCost {
 public:
  PreparedPenUpTimeCost(const PenUpTimeCost& cost, const std::vector<Vec2>& points) : cost_(cost) {
    index_.reserve(points.size());
    for (const Vec2& p : points)
      if (index_.insert(p).second) poses_.push_back(cost.end_pose(p));
  }
  double operator()(const Vec2& a, const Vec2& b) const override {
    const std::size_t ia = index_.find(a), ib = index_.find(b);
    if (ia == PointTable::npos || ib == PointTable::npos) return cost_(a, b);
    return cost_.between(a, poses_[ia], b, poses_[ib]);
  }
  double lower_bound(double d) const override { return cost_.lower_bound(d); }

 private:
  const PenUpTimeCost& cost_;
  PointTable index_;
  std::vector<PenUpTimeCost::EndPose> poses_;  // by index_'s numbering
};

}  // namespace

std::unique_ptr<MoveCost> MoveCost::prepared(const std::vector<Vec2>&) const { return nullptr; }

std::unique_ptr<MoveCost> ScaledCost::prepared(const std::vector<Vec2>& points) const {
  std::vector<Vec2> scaled;
  scaled.reserve(points.size());
  for (const Vec2& p : points) scaled.push_back(p * s_);
  std::shared_ptr<MoveCost> inner = inner_.prepared(scaled);
  if (!inner) return nullptr;
  // The scaled cost refers to the prepared inner one, which this wrapper keeps alive.
  class Owning final : public MoveCost {
   public:
    Owning(std::shared_ptr<MoveCost> in, double s) : in_(std::move(in)), scaled_(*in_, s) {}
    double operator()(const Vec2& a, const Vec2& b) const override { return scaled_(a, b); }
    double lower_bound(double d) const override { return scaled_.lower_bound(d); }

   private:
    std::shared_ptr<MoveCost> in_;
    ScaledCost scaled_;
  };
  return std::make_unique<Owning>(std::move(inner), s_);
}

double PenUpTimeCost::joint_seconds(const Vec3& a, const Vec3& b) const {
  return joint_move_seconds(kin_.inverse(a), kin_.inverse(b), jv_, ja_);
}

std::optional<JointAngles> PenUpTimeCost::raised_pose(const Vec2& p) const {
  if (!joints_) return std::nullopt;
  return kin_.inverse(cell_.paper_to_robot(p, cell_.pen_lift_mm()));
}

PenUpTimeCost::EndPose PenUpTimeCost::end_pose(const Vec2& p) const {
  EndPose e;
  e.raised = raised_pose(p);
  // The pen's rise takes the longer of the Cartesian move and the slowest joint's, from the pose on
  // the paper to the raised one.
  e.vertical_s = 0.5 * lift_drop_s_;
  if (joints_)
    e.vertical_s =
        std::max(e.vertical_s, joint_move_seconds(kin_.inverse(cell_.paper_to_robot(p)), e.raised, jv_, ja_));
  return e;
}

double PenUpTimeCost::transit_between(const Vec2& a, const std::optional<JointAngles>& qa, const Vec2& b,
                                      const std::optional<JointAngles>& qb) const {
  const double cart = cartesian_s((a - b).norm());
  return joints_ ? std::max(cart, joint_move_seconds(qa, qb, jv_, ja_)) : cart;
}

double PenUpTimeCost::transit_seconds(const Vec2& a, const Vec2& b) const {
  return transit_between(a, raised_pose(a), b, raised_pose(b));
}

PenUpMoveTiming PenUpTimeCost::timing_from_poses(const Vec2& a, const EndPose& pa, const Vec2& b,
                                                 const EndPose& pb) const {
  PenUpMoveTiming m;
  m.lift_s = pa.vertical_s;
  m.drop_s = pb.vertical_s;
  // A slower lift is the Cartesian one stretched in time: the clearance height comes later alike.
  m.clear_up_s = clear_s_ * m.lift_s / (0.5 * lift_drop_s_);
  m.clear_down_s = clear_s_ * m.drop_s / (0.5 * lift_drop_s_);
  m.transit_s = transit_between(a, pa.raised, b, pb.raised);
  m.total_s = std::max(m.lift_s + m.drop_s, m.clear_up_s + m.transit_s + m.clear_down_s);
  m.sideways_start_s = m.clear_up_s + 0.5 * (m.total_s - m.clear_up_s - m.transit_s - m.clear_down_s);
  return m;
}

PenUpMoveTiming PenUpTimeCost::move_timing(const Vec2& a, const Vec2& b) const {
  return timing_from_poses(a, end_pose(a), b, end_pose(b));
}

double PenUpTimeCost::between(const Vec2& a, const EndPose& pa, const Vec2& b, const EndPose& pb) const {
  return overlap_ ? timing_from_poses(a, pa, b, pb).total_s : combine(transit_between(a, pa.raised, b, pb.raised));
}

double PenUpTimeCost::operator()(const Vec2& a, const Vec2& b) const {
  if (!overlap_) return combine(transit_seconds(a, b));  // the lift's poses are not needed
  return between(a, end_pose(a), b, end_pose(b));
}

std::unique_ptr<MoveCost> PenUpTimeCost::prepared(const std::vector<Vec2>& points) const {
  return std::make_unique<PreparedPenUpTimeCost>(*this, points);
}

}  // namespace aisketch
