#include "apps/pipeline/time_budget.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/input_limits.hpp"

namespace aisketch {

namespace {

std::vector<Stroke> take(const std::vector<Stroke>& strokes, std::vector<std::size_t> which) {
  std::sort(which.begin(), which.end());
  std::vector<Stroke> out;
  out.reserve(which.size());
  for (const std::size_t i : which) out.push_back(strokes[i]);
  return out;
}

std::string seconds(double s) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << s << " s";
  return os.str();
}

}  // namespace

std::vector<double> stroke_draw_seconds(const Plan& plan, const Trajectory& trajectory) {
  std::vector<double> runs;
  bool in_run = false;
  for (std::size_t i = 1; i < trajectory.samples.size(); ++i) {
    const bool draw = trajectory.samples[i].phase == MotionPhase::Draw;
    if (draw && !in_run) runs.push_back(0.0);
    if (draw) runs.back() += trajectory.samples[i].t - trajectory.samples[i - 1].t;
    in_run = draw;
  }
  // A step of no length (a dot: the pen goes down and up again) draws no run.
  std::vector<double> out(plan.strokes.size(), 0.0);
  std::size_t run = 0;
  for (const PlanStep& step : plan.steps) {
    if (step.stroke >= out.size()) return {};
    if (plan.strokes[step.stroke].length() <= 1e-9) continue;
    if (run >= runs.size()) return {};
    out[step.stroke] = runs[run++];
  }
  if (run != runs.size()) return {};
  return out;
}

double AdditiveTime::seconds(const std::vector<std::size_t>& kept, double pen_up_cost) const {
  double t = pen_up_cost + per_move_s * double(kept.size() + 1);
  for (const std::size_t i : kept) t += draw_s.at(i);
  return t;
}

AdditiveTime additive_time_of(const Plan& plan, const Trajectory& trajectory, double whole_pen_up_cost) {
  AdditiveTime a;
  a.draw_s = stroke_draw_seconds(plan, trajectory);
  if (!a.valid()) return a;
  double drawing = 0;
  for (const double d : a.draw_s) drawing += d;
  a.per_move_s = (trajectory.duration() - drawing - whole_pen_up_cost) / double(plan.steps.size() + 1);
  return a;
}

std::vector<Stroke> fit_time_budget(const std::vector<Stroke>& strokes, const std::vector<StrokeImportance>& importance,
                                    double budget_s, const PlanTimeFn& probe, TimeBudgetReport* report) {
  if (importance.size() != strokes.size()) throw std::invalid_argument("fit_time_budget: one importance per stroke");
  if (!(budget_s > 0)) throw std::invalid_argument("fit_time_budget: the budget must be positive");
  TimeBudgetReport r;
  r.budget_s = budget_s;
  std::vector<std::size_t> essential, others;
  for (std::size_t i = 0; i < strokes.size(); ++i) (importance[i].essential ? essential : others).push_back(i);
  // Most important first; ties keep the original order, so the result is deterministic.
  std::stable_sort(others.begin(), others.end(),
                   [&](std::size_t a, std::size_t b) { return importance[a].score > importance[b].score; });
  r.essential = int(essential.size());
  auto kept_with = [&](std::size_t k) {
    std::vector<std::size_t> which = essential;
    which.insert(which.end(), others.begin(), others.begin() + std::ptrdiff_t(k));
    return which;
  };
  auto time_with = [&](std::size_t k) {
    ++r.probes;
    std::vector<std::size_t> which = kept_with(k);
    std::sort(which.begin(), which.end());
    return probe(which);
  };

  r.full_s = time_with(others.size());
  r.fitted_s = r.full_s;
  std::size_t best = others.size();
  if (r.full_s > budget_s) {
    r.shortest_s = essential.empty() ? 0.0 : time_with(0);
    if (r.shortest_s > budget_s) {
      throw LimitError("a time budget of " + seconds(budget_s) + " cannot be met: the facial features alone take " +
                       seconds(r.shortest_s) + " on the arm (the shortest possible drawing; the full drawing takes " +
                       seconds(r.full_s) + ")");
    }
    // The largest k with time_with(k) ≤ budget: lo always fits, hi never does. When not even the most
    // important remaining stroke fits beside the essential ones (a fill that alone takes longer than
    // the budget), it can never be kept: it is set aside, not left to block every stroke after it.
    std::size_t hi = others.size();
    double first_alone_s = -1;
    for (;;) {
      std::size_t lo = 0;
      r.fitted_s = r.shortest_s;
      while (hi - lo > 1) {
        const std::size_t mid = lo + (hi - lo) / 2;
        const double t = time_with(mid);
        if (t <= budget_s)
          lo = mid, r.fitted_s = t;
        else
          hi = mid;
      }
      best = lo;
      if (best > 0 || others.empty() || r.strokes_oversized >= kMaxOversizedStrokes) break;
      if (first_alone_s < 0) first_alone_s = time_with(1);  // the first one set aside, for the refusal
      others.erase(others.begin());
      ++r.strokes_oversized;
      if (others.empty()) break;
      hi = others.size();
      const double t = time_with(hi);
      if (t <= budget_s) {
        best = hi, r.fitted_s = t;
        break;
      }
    }
    if (best == 0 && essential.empty()) {
      throw LimitError("a time budget of " + seconds(budget_s) +
                       " leaves nothing to draw: the most important stroke alone takes " + seconds(first_alone_s) +
                       " on the arm" +
                       (r.strokes_oversized > 1 ? ", as do the " + std::to_string(r.strokes_oversized - 1) + " next"
                                                : std::string()) +
                       " (the full drawing takes " + seconds(r.full_s) + ")");
    }
  } else {
    r.shortest_s = 0.0;  // nothing to drop: not probed
  }
  const std::vector<std::size_t> kept = kept_with(best);
  std::vector<bool> is_kept(strokes.size(), false);
  for (const std::size_t i : kept) is_kept[i] = true;
  for (std::size_t i = 0; i < strokes.size(); ++i)
    (is_kept[i] ? r.length_kept_mm : r.length_dropped_mm) += strokes[i].length();
  r.strokes_kept = int(kept.size());
  r.strokes_dropped = int(strokes.size() - kept.size());
  if (report) *report = r;
  return take(strokes, kept);
}

}  // namespace aisketch
