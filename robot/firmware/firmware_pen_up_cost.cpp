#include "robot/firmware/firmware_pen_up_cost.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "kinematics/firmware_constants.hpp"
#include "robot/firmware/grbl_planner.hpp"
#include "robot/firmware/rapid_moves.hpp"
#include "solvers/point_table.hpp"

namespace aisketch {

namespace {

using firmware::kStepsPerDeg;
using firmware::kStepsPerUnit;

// Steps from the zero angles, rounded. Only differences of them are used, so the power-up pose the
// board counts from (FirmwareInterpreter) drops out, up to a step.
std::array<std::int32_t, 3> steps_of(const JointAngles& q) {
  return {std::int32_t(std::lround(q.lower * kStepsPerDeg)), std::int32_t(std::lround(q.upper * kStepsPerDeg)),
          std::int32_t(std::lround(q.base * kStepsPerDeg))};
}

Vec3 units_of(const std::array<std::int32_t, 3>& s) { return Vec3(s[0], s[1], s[2]) / kStepsPerUnit; }

// A G0 block's acceleration along unit direction u (units/min²) with every axis capped at
// g0_accel (units/s²): the axis that moves most sets it.
double block_accel(const Vec3& u, double g0_accel) { return g0_accel * 3600.0 / u.cwiseAbs().maxCoeff(); }

// Grbl's junction speed² limit between blocks with unit directions `in` and `out`, at acceleration a.
double junction_sqr(const Vec3& in, const Vec3& out, double a, const FirmwareSetup& fw) {
  return grbl_junction_sqr(-in.dot(out), a, fw.junction_deviation);
}

// The G0 F of a hop of tool_mm over the given joint units: the ceiling, unless a triangle profile at
// that F would carry the tool faster than the travel speed on average over the hop.
double hop_feed(double units, double tool_mm, const FirmwareSetup& fw) {
  if (units <= 0 || tool_mm <= 0) return fw.max_feed;
  const double peak_units_s = std::min(fw.max_feed / 60.0, std::sqrt(fw.g0_accel * units));
  const double tool_per_unit = tool_mm / units;
  if (peak_units_s * tool_per_unit <= fw.travel_speed_mm_s) return fw.max_feed;
  return std::clamp(fw.travel_speed_mm_s / tool_per_unit * 60.0, 1.0, fw.max_feed);
}

// Seconds of the lift at a, the hop and the drop at b, from rest to rest, as Grbl plans three blocks
// in a ring that never fills: junction speeds, a reverse and a forward pass, each block's ramp.
// Grbl takes a junction's acceleration from the block after it, which makes a move and its reverse
// differ by a little; the smaller of the two blocks' is taken here, so the cost is symmetric as the
// ordering needs.
double lift_hop_drop_seconds(const FirmwarePenUpCost::End& a, const FirmwarePenUpCost::End& b, double tool_mm,
                             const FirmwareSetup& fw, const FirmwarePenUpCost::Boundary& edge = {}) {
  struct Block {
    double length, accel, nominal_sqr, entry_sqr, tool_mm;
  };
  const double lift_nominal_sqr = fw.max_feed * fw.max_feed, clearance_mm = fw.clearance_mm;
  // A junction's acceleration: the smaller block's for the ordering (symmetric), the larger for a bound.
  auto pick = [&edge](double x, double y) { return edge.ceiling_feed ? std::max(x, y) : std::min(x, y); };
  std::array<Block, 3> blocks{};
  int n = 0;
  if (a.length > 0) blocks[std::size_t(n++)] = {a.length, a.accel, lift_nominal_sqr, lift_nominal_sqr, clearance_mm};
  const bool hop = a.raised_steps != b.raised_steps;
  const Vec3 d = b.raised - a.raised;
  const double hop_length = hop ? d.norm() : 0.0;
  if (hop) {
    const Vec3 u = d / hop_length;
    const double f = edge.ceiling_feed ? fw.max_feed : hop_feed(hop_length, tool_mm, fw),
                 accel = block_accel(u, fw.g0_accel);
    double entry = a.length > 0 ? 0.0 : f * f;  // without a lift the hop meets whatever came before
    if (a.length > 0) entry = std::min({junction_sqr(a.up, u, pick(accel, a.accel), fw), f * f, lift_nominal_sqr});
    blocks[std::size_t(n++)] = {hop_length, accel, f * f, entry, tool_mm};
    if (b.length > 0)
      blocks[std::size_t(n++)] = {b.length, b.accel, lift_nominal_sqr,
                                  std::min({junction_sqr(u, -b.up, pick(accel, b.accel), fw), f * f, lift_nominal_sqr}),
                                  clearance_mm};
  } else if (b.length > 0) {
    // Up and straight back down: a reversal, which Grbl takes from a stop.
    blocks[std::size_t(n++)] = {b.length, b.accel, lift_nominal_sqr, 0.0, clearance_mm};
  }
  // Reverse pass from the exit speed after the last block (a stop unless edge says otherwise), then the
  // forward pass from the entry speed before the first.
  double exit_sqr = n > 0 ? std::min(edge.exit_sqr, blocks[std::size_t(n - 1)].nominal_sqr) : 0.0;
  const double last_exit_sqr = exit_sqr;
  for (int k = n - 1; k >= 0; --k) {
    Block& blk = blocks[std::size_t(k)];
    blk.entry_sqr = std::min(blk.entry_sqr, exit_sqr + 2 * blk.accel * blk.length);
    exit_sqr = blk.entry_sqr;
  }
  if (n > 0) blocks[0].entry_sqr = std::min(blocks[0].entry_sqr, std::min(edge.entry_sqr, blocks[0].nominal_sqr));
  for (int k = 0; k + 1 < n; ++k) {
    const Block& blk = blocks[std::size_t(k)];
    Block& next = blocks[std::size_t(k + 1)];
    next.entry_sqr = std::min(next.entry_sqr, blk.entry_sqr + 2 * blk.accel * blk.length);
  }
  double seconds = 0, top = 0;
  for (int k = 0; k < n; ++k) {
    const Block& blk = blocks[std::size_t(k)];
    const double exit = k + 1 < n ? std::sqrt(blocks[std::size_t(k + 1)].entry_sqr) : std::sqrt(last_exit_sqr);
    double t = 60.0 * grbl_block_minutes(blk.length, blk.entry_sqr, exit, blk.nominal_sqr, blk.accel, top);
    // The passes give every block its pointwise highest speed, so each block's time bounds it alone,
    // and so does its tool travel at the cap.
    if (edge.cap_mm_s > 0) t = std::max(t, blk.tool_mm / edge.cap_mm_s);
    seconds += t;
  }
  return seconds;
}

// FirmwarePenUpCost between a fixed set of points: each point's end computed once, and each pair's
// cost remembered (for up to kCachedEnds points; the search asks for the same pairs again and again).
class PreparedFirmwarePenUpCost final : public MoveCost {
 public:
  static constexpr std::size_t kCachedEnds = 1024;  // 8 MB of remembered pairs at most

  PreparedFirmwarePenUpCost(const FirmwarePenUpCost& cost, const std::vector<Vec2>& points) : cost_(cost) {
    index_.reserve(points.size());
    for (const Vec2& p : points) {
      if (index_.insert(p).second) {
        ends_.push_back(cost.end(p));
        points_.push_back(p);
      }
    }
    if (ends_.size() <= kCachedEnds) pairs_.assign(ends_.size() * ends_.size(), -1.0);
  }
  double operator()(const Vec2& a, const Vec2& b) const override {
    const std::size_t ia = index_.find(a), ib = index_.find(b);
    if (ia == PointTable::npos || ib == PointTable::npos) return cost_(a, b);
    const std::size_t i = std::min(ia, ib), j = std::max(ia, ib);
    if (pairs_.empty()) return cost_.between(points_[i], ends_[i], points_[j], ends_[j]);
    double& c = pairs_[i * ends_.size() + j];
    if (c < 0) c = cost_.between(points_[i], ends_[i], points_[j], ends_[j]);
    return c;
  }
  double lower_bound(double d) const override { return cost_.lower_bound(d); }

 private:
  const FirmwarePenUpCost& cost_;
  PointTable index_;
  std::vector<FirmwarePenUpCost::End> ends_;
  std::vector<Vec2> points_;
  mutable std::vector<double> pairs_;  // −1: not yet asked for
};

}  // namespace

FirmwarePenUpCost::FirmwarePenUpCost(const RobotProfile& profile)
    : FirmwarePenUpCost(profile, firmware_setup(profile).g0_accel) {}

FirmwarePenUpCost::FirmwarePenUpCost(const RobotProfile& profile, double g0_accel)
    : cell_(profile), kin_(profile), fw_(firmware_setup(profile)) {
  fw_.g0_accel = g0_accel;
  // Over a 9 × 9 grid of the paper: the shortest lift, and the most tool travel per joint unit
  // (short steps in eight directions at clearance height).
  double shortest = 1e9, most = 0;
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      const Vec2 p(cell_.paper_width_mm() * i / 8.0, cell_.paper_height_mm() * j / 8.0);
      const End e = end(p);
      if (e.reachable) shortest = std::min(shortest, e.length);
      const auto q0 = kin_.inverse(cell_.paper_to_robot(p, fw_.clearance_mm));
      if (!q0) continue;
      for (int k = 0; k < 8; ++k) {
        const Vec2 step = 2.0 * Vec2(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
        const auto q1 = kin_.inverse(cell_.paper_to_robot(p + step, fw_.clearance_mm));
        if (!q1) continue;
        const double units = std::sqrt(std::pow(q1->base - q0->base, 2) + std::pow(q1->lower - q0->lower, 2) +
                                       std::pow(q1->upper - q0->upper, 2)) /
                             firmware::kDegPerUnit;
        if (units > 0) most = std::max(most, step.norm() / units);
      }
    }
  }
  min_lift_units_ = shortest < 1e9 ? shortest : 0.0;
  mm_per_unit_ = most > 0 ? most : 1e9;
}

// The move runs from rest to rest along at least a lift, a drop and the fewest joint units the
// distance allows, at no more than √3 times the G0 acceleration along its path (the axis moving
// most sets a block's) and the G0's top speed; a tenth off for the grid the extremes come from.
double FirmwarePenUpCost::lower_bound(double d) const {
  const double units = 2.0 * min_lift_units_ + d / mm_per_unit_;
  const double a = std::sqrt(3.0) * fw_.g0_accel, v = fw_.max_feed / 60.0;  // units/s², units/s
  return 0.9 * (units <= v * v / a ? 2.0 * std::sqrt(units / a) : units / v + v / a);
}

FirmwarePenUpCost::End FirmwarePenUpCost::end(const Vec2& p) const {
  End e;
  const auto q0 = kin_.inverse(cell_.paper_to_robot(p)), q1 = kin_.inverse(cell_.paper_to_robot(p, fw_.clearance_mm));
  if (!q0 || !q1) return e;
  e.reachable = true;
  e.raised_steps = steps_of(*q1);
  e.raised = units_of(e.raised_steps);
  const Vec3 lift = e.raised - units_of(steps_of(*q0));
  e.length = lift.norm();
  if (e.length > 0) {
    e.up = lift / e.length;
    e.accel = block_accel(e.up, fw_.g0_accel);
  }
  return e;
}

double FirmwarePenUpCost::between(const Vec2& a, const End& ea, const Vec2& b, const End& eb) const {
  if (!ea.reachable || !eb.reachable) return 0.0;
  // One direction for both, so that rounding cannot tell a move from its reverse.
  const bool swap = std::tie(eb.raised_steps, eb.length) < std::tie(ea.raised_steps, ea.length);
  return swap ? lift_hop_drop_seconds(eb, ea, (b - a).norm(), fw_) : lift_hop_drop_seconds(ea, eb, (a - b).norm(), fw_);
}

double FirmwarePenUpCost::operator()(const Vec2& a, const Vec2& b) const { return between(a, end(a), b, end(b)); }

double FirmwarePenUpCost::between(const Vec2& a, const End& ea, const Vec2& b, const End& eb,
                                  const Boundary& edge) const {
  if (!ea.reachable || !eb.reachable) return 0.0;
  return lift_hop_drop_seconds(ea, eb, (a - b).norm(), fw_, edge);
}

FirmwarePenUpCost::End FirmwarePenUpCost::resting_at(const Vec3& robot_mm) const {
  End e;
  const auto q = kin_.inverse(robot_mm);
  if (!q) return e;
  e.reachable = true;
  e.raised_steps = steps_of(*q);
  e.raised = units_of(e.raised_steps);
  return e;
}

std::unique_ptr<MoveCost> FirmwarePenUpCost::prepared(const std::vector<Vec2>& points) const {
  return std::make_unique<PreparedFirmwarePenUpCost>(*this, points);
}

}  // namespace aisketch
