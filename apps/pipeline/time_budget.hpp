// `--time-budget S`: the strokes to draw so that the drawing fits S seconds on the arm. The essential
// strokes (facial features) always stay; of the others the highest-scoring are kept (planning/
// stroke_importance), as many as fit, found by a binary search over how many, each probe a fast
// whole plan of the candidate set (greedy order, the real timing).
#pragma once

#include <functional>
#include <vector>

#include "core/plan.hpp"
#include "core/stroke.hpp"
#include "core/trajectory.hpp"
#include "planning/stroke_importance.hpp"

namespace aisketch {

struct TimeBudgetReport {
  double budget_s = 0.0;
  double full_s = 0.0;      // every stroke, as the probe plans it
  double fitted_s = 0.0;    // the kept strokes, as the probe plans them
  double shortest_s = 0.0;  // the essential strokes alone, as the probe plans it (0: none, or nothing had to go)
  double planned_s = 0.0;   // the final plan's own time (set by the pipeline)
  double on_arm_s = 0.0;    // the final plan on the arm, what the budget holds for (the pipeline: the firmware model)
  int strokes_kept = 0, strokes_dropped = 0, essential = 0;
  int strokes_oversized = 0;  // of the dropped: those too long to fit beside the essential ones at all
  double length_kept_mm = 0.0, length_dropped_mm = 0.0;
  int probes = 0;
  double f_full = -1.0, f_kept = -1.0;  // F of every stroke and of the kept ones against the sketch (-1: not measured)
};

// Seconds on the arm of drawing the strokes `kept` names (indices into fit_time_budget's strokes,
// ascending).
using PlanTimeFn = std::function<double(const std::vector<std::size_t>& kept)>;

// Seconds of drawing each of `plan`'s strokes (indexed as plan.strokes) in its timed trajectory: the
// k-th run of pen-down drawing samples is the k-th step's. Each stroke is drawn from rest to rest, so
// its time does not depend on the others, and a probe can add them up with the pen-up moves' cost.
// A dot (a stroke of no length) takes none. Empty when the runs do not match the steps.
std::vector<double> stroke_draw_seconds(const Plan& plan, const Trajectory& trajectory);

// A probe's seconds: the kept strokes' drawing times, the pen-up moves' cost of their order, and for
// each of those moves what the timed plan spent beyond its cost (the moves from and to home run in 3-D
// from the home height, and moves end on the sample grid): measured on the whole plan as
// (duration − drawing − cost) / moves.
struct AdditiveTime {
  std::vector<double> draw_s;  // per stroke (stroke_draw_seconds)
  double per_move_s = 0.0;     // timed beyond the cost, per pen-up move
  bool valid() const { return !draw_s.empty(); }
  // `pen_up_cost`: of the kept strokes' order, home to home, over kept.size() + 1 moves.
  double seconds(const std::vector<std::size_t>& kept, double pen_up_cost) const;
};
// `whole_pen_up_cost`: the order's cost of `plan` (OrderStats::pen_up_cost). Invalid when the split is.
AdditiveTime additive_time_of(const Plan& plan, const Trajectory& trajectory, double whole_pen_up_cost);

// At most this many of the most important strokes are set aside as too long to fit at all before a
// budget that fits none is refused.
constexpr int kMaxOversizedStrokes = 16;

// The kept strokes, in their original order: the essential ones and as many of the most important
// others as fit, passing over a most important stroke that cannot fit beside the essential ones at
// all (kMaxOversizedStrokes at most). Throws LimitError naming the shortest possible time when the
// essential strokes alone take longer than the budget, or when it leaves no stroke at all.
std::vector<Stroke> fit_time_budget(const std::vector<Stroke>& strokes, const std::vector<StrokeImportance>& importance,
                                    double budget_s, const PlanTimeFn& probe, TimeBudgetReport* report);

}  // namespace aisketch
