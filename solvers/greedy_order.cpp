#include "solvers/greedy_order.hpp"

#include "solvers/point_index.hpp"

namespace aisketch {

std::vector<PlanStep> greedy_steps(const std::vector<Stroke>& strokes, const Vec2& start,
                                   std::optional<std::size_t> first_stroke) {
  struct Candidate {
    std::size_t stroke, vertex;
    bool back;
  };
  std::vector<Vec2> pts;
  std::vector<Candidate> what;
  std::vector<std::vector<int>> of_stroke(strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& s = strokes[i];
    if (s.points.empty()) continue;
    auto add = [&](std::size_t v, bool back) {
      of_stroke[i].push_back(int(pts.size()));
      pts.push_back(s.points[v]);
      what.push_back({i, v, back});
    };
    if (s.closed) {
      for (std::size_t v = 0; v < s.points.size(); ++v) add(v, false);
    } else {
      add(0, false);
      if (s.points.size() > 1) add(s.points.size() - 1, true);
    }
  }
  PointIndex index(pts);
  std::vector<PlanStep> steps;
  Vec2 pen = start;
  auto take = [&](const PlanStep& step) {
    steps.push_back(step);
    for (int p : of_stroke[step.stroke]) index.remove(p);
    const Stroke& s = strokes[step.stroke];
    pen = s.closed ? s.points[step.start_vertex] : (step.reversed ? s.points.front() : s.points.back());
  };
  if (first_stroke && *first_stroke < strokes.size() && !strokes[*first_stroke].points.empty())
    take({*first_stroke, false, 0});
  while (index.size() > 0) {
    const Candidate& c = what[std::size_t(index.nearest(pen))];
    take({c.stroke, c.back, strokes[c.stroke].closed ? c.vertex : 0});
  }
  return steps;
}

Plan order_greedy(std::vector<Stroke> strokes, const Vec2& home_mm) {
  Plan plan;
  plan.home_mm = home_mm;
  plan.strokes = std::move(strokes);
  plan.steps = greedy_steps(plan.strokes, home_mm);
  for (std::size_t i = 0; i < plan.strokes.size(); ++i)
    if (plan.strokes[i].points.empty()) plan.steps.push_back({i, false, 0});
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
