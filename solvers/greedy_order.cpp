#include "solvers/greedy_order.hpp"

#include <limits>

namespace aisketch {

Plan order_greedy(std::vector<Stroke> strokes, const Vec2& home_mm) {
  Plan plan;
  plan.home_mm = home_mm;
  plan.strokes = std::move(strokes);
  const std::size_t n = plan.strokes.size();
  std::vector<bool> done(n, false);
  Vec2 pen = home_mm;
  for (std::size_t k = 0; k < n; ++k) {
    double best = std::numeric_limits<double>::infinity();
    PlanStep pick;
    for (std::size_t i = 0; i < n; ++i) {
      if (done[i]) continue;
      const Stroke& s = plan.strokes[i];
      if (s.points.empty()) { best = -1; pick = {i, false, 0}; break; }
      if (s.closed) {
        for (std::size_t v = 0; v < s.points.size(); ++v) {
          const double d = (s.points[v] - pen).squaredNorm();
          if (d < best) { best = d; pick = {i, false, v}; }
        }
      } else {
        const double d0 = (s.points.front() - pen).squaredNorm(), d1 = (s.points.back() - pen).squaredNorm();
        if (d0 < best) { best = d0; pick = {i, false, 0}; }
        if (d1 < best) { best = d1; pick = {i, true, 0}; }
      }
    }
    done[pick.stroke] = true;
    plan.steps.push_back(pick);
    const auto pts = plan.drawn_points(pick);
    if (!pts.empty()) pen = pts.back();
  }
  connect_pen_up_moves(plan);
  return plan;
}

void connect_pen_up_moves(Plan& plan) {
  plan.moves.clear();
  Vec2 pen = plan.home_mm;
  for (const PlanStep& step : plan.steps) {
    const auto pts = plan.drawn_points(step);
    if (pts.empty()) continue;
    plan.moves.push_back({pen, pts.front(), {}});
    pen = pts.back();
  }
  plan.moves.push_back({pen, plan.home_mm, {}});
}

}  // namespace aisketch
