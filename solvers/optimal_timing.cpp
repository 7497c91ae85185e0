#include "solvers/optimal_timing.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/workcell.hpp"
#include "solvers/corner_blending.hpp"
#include "solvers/topp/joint_path.hpp"
#include "solvers/topp/phase_constraints.hpp"
#include "solvers/topp/reachability_solver.hpp"
#include "solvers/trajectory_builder.hpp"

namespace aisketch {

namespace {

constexpr double kCuspTurnDeg = 150.0;     // a turn no blending arc rounds
constexpr double kUnblendedTurnDeg = 0.1;  // with no blending, the turns the arm must stop at

// Pieces of a polyline between vertices where it turns by more than max_turn_deg. Repeated points
// are dropped first, so that a cusp drawn as A, B, B, A is still seen.
std::vector<std::vector<Vec2>> split_at_cusps(const std::vector<Vec2>& input, double max_turn_deg) {
  std::vector<Vec2> pts;
  for (const Vec2& p : input)
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  std::vector<std::vector<Vec2>> out{{}};
  const double cos_limit = std::cos(max_turn_deg * 3.14159265358979323846 / 180.0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    out.back().push_back(pts[i]);
    if (i == 0 || i + 1 == pts.size()) continue;
    const Vec2 u = pts[i] - pts[i - 1], v = pts[i + 1] - pts[i];
    if (u.normalized().dot(v.normalized()) < cos_limit) out.push_back({pts[i]});
  }
  return out;
}

Trajectory with_tolerance(Trajectory t, double tolerance_mm) {
  t.path_tolerance_mm = tolerance_mm;
  return t;
}

}  // namespace

Trajectory time_plan_optimal(const Plan& plan, const RobotProfile& profile, const OptimalTimingOptions& o) {
  const Workcell cell(profile);
  const UarmKinematics kin(profile);
  const double v_travel = profile.motion.travel_speed_mm_s.value;
  JointMotionLimits lim;
  lim.speed_deg_s = profile.motion.joint_speed_deg_s.value * o.speed_margin;
  lim.accel_deg_s2 = profile.motion.joint_accel_deg_s2.value * o.accel_margin;
  lim.path_speed_mm_s = profile.motion.draw_speed_mm_s.value;
  const double blend_mm = share_path_tolerance(o.max_corner_deviation_mm).blend_mm;
  TrajectoryBuilder b(profile, o.sample_period_s);
  b.start(cell.home());
  bool first = true;
  // Progress counts the stroke vertices timed, so that one long stroke reports as it goes.
  std::size_t vertices_total = 0, vertices_done = 0;
  if (o.progress)
    for (const PlanStep& step : plan.steps) vertices_total += plan.drawn_points(step).size();
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    if (b.sample_count() > o.max_samples) throw limit_exceeded("trajectory samples", b.sample_count(), o.max_samples);
    const PlanStep& step = plan.steps[k];
    const auto pts = plan.drawn_points(step);
    if (pts.empty()) continue;
    if (k < plan.moves.size() && !plan.moves[k].via.empty()) {
      b.routed_move(plan.moves[k].via, cell.paper_to_robot(pts.front()), !first);
    } else if (first || !o.overlap_lifts) {
      if (!first) b.line_to(b.position() + Vec3(0, 0, profile.pen_lift_mm), v_travel, MotionPhase::Lift);
      b.line_to(cell.paper_to_robot(pts.front(), profile.pen_lift_mm), v_travel, MotionPhase::Travel);
      b.line_to(cell.paper_to_robot(pts.front()), v_travel, MotionPhase::Drop);
    } else {
      b.pen_up_move(cell.paper_to_robot(pts.front()));
    }
    first = false;
    // Where the stroke doubles back no arc can blend the corner: the arm stops there, so each piece
    // between such cusps is timed on its own, from rest to rest. Without blending, every corner is one.
    for (const auto& piece : split_at_cusps(pts, blend_mm > 0 ? kCuspTurnDeg : kUnblendedTurnDeg)) {
      report_progress(o.progress, std::min(vertices_done, vertices_total), vertices_total);
      vertices_done += piece.size() - 1;  // pieces share their end vertices
      if (b.sample_count() > o.max_samples) throw limit_exceeded("trajectory samples", b.sample_count(), o.max_samples);
      double length = 0;
      for (std::size_t i = 1; i < piece.size(); ++i) length += (piece[i] - piece[i - 1]).norm();
      if (length <= 1e-9) continue;
      const SampledPath path = blend_and_sample(piece, blend_mm, std::min(o.grid_mm, length / 8));
      const PhaseProfile prof = solve_reachability(joint_phase_constraints(joint_path(path, cell, kin), lim));
      std::vector<Vec3> xyz(path.p.size());
      for (std::size_t i = 0; i < path.p.size(); ++i) xyz[i] = cell.paper_to_robot(path.p[i]);
      b.timed_path(xyz, prof.t, path.knot, MotionPhase::Draw);
    }
  }
  if (plan.moves.size() > plan.steps.size() && !plan.moves[plan.steps.size()].via.empty()) {
    b.routed_move(plan.moves[plan.steps.size()].via, cell.home(), !first);
    return with_tolerance(b.take(), o.max_corner_deviation_mm);
  }
  if (!first) b.line_to(b.position() + Vec3(0, 0, profile.pen_lift_mm), v_travel, MotionPhase::Lift);
  b.line_to(cell.home(), v_travel, MotionPhase::Travel);
  return with_tolerance(b.take(), o.max_corner_deviation_mm);
}

}  // namespace aisketch
