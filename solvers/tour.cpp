#include "solvers/tour.hpp"

#include <stdexcept>
#include <string>

namespace aisketch {

Tour::Tour(const std::vector<Stroke>& strokes, Vec2 home, std::vector<PlanStep> steps)
    : strokes_(&strokes), home_(std::move(home)), steps_(std::move(steps)) {
  ends_.reserve(strokes.size());
  closed_.reserve(strokes.size());
  for (const Stroke& s : strokes) {
    closed_.push_back(s.closed ? 1 : 0);
    ends_.push_back(s.points.empty() ? std::array<Vec2, 2>{home_, home_}
                                     : std::array<Vec2, 2>{s.points.front(), s.points.back()});
  }
}

double Tour::total(const MoveCost& c) const {
  if (steps_.empty()) return 0.0;  // nothing to draw: the pen never moves
  double t = 0;
  for (long k = -1; k < long(steps_.size()); ++k) t += edge(k, c);
  return t;
}

double Tour::total_distance() const {
  if (steps_.empty()) return 0.0;
  double t = 0;
  for (long k = -1; k < long(steps_.size()); ++k) t += (exit(k) - entry(k + 1)).norm();
  return t;
}

void check_permutation(const std::vector<PlanStep>& steps, const std::vector<Stroke>& strokes) {
  std::vector<char> seen(strokes.size(), 0);
  if (steps.size() != strokes.size())
    throw std::logic_error("order has " + std::to_string(steps.size()) + " steps for " +
                           std::to_string(strokes.size()) + " strokes");
  for (const PlanStep& s : steps) {
    if (s.stroke >= strokes.size() || seen[s.stroke])
      throw std::logic_error("order repeats or misses stroke " + std::to_string(s.stroke));
    seen[s.stroke] = 1;
    if (s.start_vertex >= std::max<std::size_t>(1, strokes[s.stroke].points.size()))
      throw std::logic_error("bad start vertex");
  }
}

}  // namespace aisketch
