#include "solvers/trapezoid_timing.hpp"

#include "kinematics/workcell.hpp"
#include "solvers/trajectory_builder.hpp"

namespace aisketch {

Trajectory time_plan_trapezoidal(const Plan& plan, const RobotProfile& profile, const TrapezoidTimingOptions& options) {
  const Workcell cell(profile);
  const double v_draw = profile.motion.draw_speed_mm_s.value, v_travel = profile.motion.travel_speed_mm_s.value;
  TrajectoryBuilder b(profile, options.sample_period_s);
  b.start(cell.home());
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const auto pts = plan.drawn_points(plan.steps[k]);
    if (pts.empty()) continue;
    if (k < plan.moves.size() && !plan.moves[k].via.empty()) {
      b.routed_move(plan.moves[k].via, cell.paper_to_robot(pts.front()), false);  // already lifted
    } else {
      b.line_to(cell.paper_to_robot(pts.front(), profile.pen_lift_mm), v_travel, MotionPhase::Travel);
      b.line_to(cell.paper_to_robot(pts.front()), v_travel, MotionPhase::Drop);
    }
    for (std::size_t i = 1; i < pts.size(); ++i) b.line_to(cell.paper_to_robot(pts[i]), v_draw, MotionPhase::Draw);
    b.line_to(cell.paper_to_robot(pts.back(), profile.pen_lift_mm), v_travel, MotionPhase::Lift);
  }
  if (plan.moves.size() > plan.steps.size() && !plan.moves[plan.steps.size()].via.empty())
    b.routed_move(plan.moves[plan.steps.size()].via, cell.home(), false);
  else
    b.line_to(cell.home(), v_travel, MotionPhase::Travel);
  return b.take();
}

}  // namespace aisketch
