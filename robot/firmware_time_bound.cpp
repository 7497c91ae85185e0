#include "robot/firmware_time_bound.hpp"

#include <cmath>

#include "robot/gcode_parser.hpp"
#include "solvers/order_bound.hpp"

namespace aisketch {

namespace {

// A pen-up move's time at the travel cap along the shortest path over clearance height; it depends
// on the distance alone, so it is its own distance-only bound.
class ClearanceHopTime final : public MoveCost {
 public:
  ClearanceHopTime(double clearance_mm, double speed_mm_s) : rise_(2 * clearance_mm), v_(speed_mm_s) {}
  double operator()(const Vec2& a, const Vec2& b) const override { return lower_bound((a - b).norm()); }
  double lower_bound(double d) const override { return std::hypot(d, rise_) / v_; }

 private:
  double rise_, v_;
};

}  // namespace

FirmwareTimeBound firmware_time_bound(const Plan& plan, const std::string& gcode, const RobotProfile& profile) {
  FirmwareTimeBound b;
  const std::vector<ToolpathPoint> path = gcode_toolpath(gcode, profile);
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].pen_down && path[i - 1].pen_down) b.pen_down_mm += (path[i].tool_mm - path[i - 1].tool_mm).norm();
  }
  b.pen_down_s = b.pen_down_mm / profile.motion.draw_speed_mm_s.value;
  const ClearanceHopTime hop(profile.pen_clearance_mm, profile.motion.travel_speed_mm_s.value);
  const OrderBound order = order_lower_bound(plan.strokes, plan.home_mm, hop);
  b.pen_up_s = order.value;
  b.pen_up_method = order.method;
  return b;
}

}  // namespace aisketch
