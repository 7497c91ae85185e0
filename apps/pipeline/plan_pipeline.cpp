#include "apps/pipeline/plan_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>

#include <opencv2/core.hpp>

#include "core/ink_mask.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "core/input_error.hpp"
#include "core/input_limits.hpp"
#include "planning/raster_input.hpp"
#include "planning/stroke_filters.hpp"
#include "planning/stroke_importance.hpp"
#include "io/svg_reader.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "solvers/optimal_timing.hpp"
#include "solvers/trapezoid_timing.hpp"

namespace aisketch {

namespace {

// Runs and times the declared stages (plan_stages); a stage not declared is a bug.
class StageClock {
 public:
  StageClock(StageTimes& out, const ProgressFn& progress, std::vector<std::string> declared)
      : out_(out), progress_(progress), declared_(std::move(declared)) {}
  template <class F>
  auto run(const std::string& name, F&& f) {
    if (std::find(declared_.begin(), declared_.end(), name) == declared_.end())
      throw std::logic_error("the plan pipeline ran the undeclared stage '" + name + "'");
    if (progress_) progress_(name);
    const auto t0 = std::chrono::steady_clock::now();
    auto result = f();
    out_.emplace_back(name, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    return result;
  }

 private:
  StageTimes& out_;
  const ProgressFn& progress_;
  std::vector<std::string> declared_;
};

// The plan's trajectory under the timing mode asked for; optimal timing that fails falls back to
// trapezoidal timing with a warning, and the rewrite recorded in rewrites.
Trajectory time_plan(const Plan& plan, const PlanOptions& options, const StageProgress& within,
                     std::vector<std::string>* warnings, std::vector<std::string>* rewrites = nullptr) {
  auto trapezoid = [&] {
    Trajectory t = time_plan_trapezoidal(plan, options.profile, TrapezoidTimingOptions{options.sample_period_s});
    t.path_tolerance_mm = options.corner_deviation_mm;  // no corner is blended; the writer may take its share
    return t;
  };
  if (options.timing != TimingMode::Optimal) return trapezoid();
  OptimalTimingOptions t;
  t.sample_period_s = options.sample_period_s;
  t.max_corner_deviation_mm = options.corner_deviation_mm;
  t.progress = within;
  try {
    return time_plan_optimal(plan, options.profile, t);
  } catch (const std::invalid_argument& e) {
    const std::string why = std::string("optimal timing failed (") + e.what() + "); trapezoidal timing used instead";
    if (warnings) warnings->push_back(why);
    if (rewrites) rewrites->push_back("timing: optimal -> trapezoid (" + why + ")");
    return trapezoid();  // the check names the point
  }
}

// Seconds on the arm: the firmware 4.10 model's time for the plan's G-code with the board's CPU
// (uarm_swift_pro_4 profiles, as the report's time on the arm), the plan's own time otherwise.
double seconds_on_arm(const Trajectory& t, const RobotProfile& profile) {
  return seconds_on_board(trajectory_to_gcode(t, profile), profile).value_or(t.duration());
}

// The strokes that fit options.time_budget_s. A probe of a candidate set is the order mode's greedy
// construction (file and paper orders kept) under the pen-up time cost, plus each kept stroke's own
// drawing time, taken once from a fast plan of every stroke (AdditiveTime): the strokes are drawn rest
// to rest, so only the moves between them change with the set. (Where that split fails, each
// probe is a whole fast plan: order, routing, timing.) The arm takes longer than the plan's own timing,
// and by more when fewer, farther apart strokes are kept (2-13% on portraits at 45 s, where the whole
// drawing's ratio is about 1): so the fit is made twice, the second time with the probes scaled by the
// arm's time over the probe's on the first fit's strokes, those strokes planned as the final plan
// will be (its order mode and `final_cost`, which may be the firmware's own).
std::vector<Stroke> strokes_within_budget(const std::vector<Stroke>& strokes, const std::optional<SketchRaster>& frame,
                                          const PlanOptions& options, const OrderOptions& order, const MoveCost& cost,
                                          const MoveCost& final_cost, Vec2 home, double budget_s,
                                          TimeBudgetReport* report) {
  OrderOptions fast = order;
  if (fast.mode != OrderMode::File && fast.mode != OrderMode::Paper) fast.mode = OrderMode::Greedy;
  fast.compute_bound = false;
  // Ordered under a cost, routed and timed, as the final plan will be but unclocked.
  struct Planned {
    Plan plan;
    Trajectory trajectory;
  };
  const auto plan_of = [&](std::vector<Stroke> candidate, const MoveCost& c, const OrderOptions& o, OrderStats* stats) {
    Planned p{order_strokes(std::move(candidate), home, c, o, stats), {}};
    route_pen_up_moves(p.plan, options.profile);
    p.trajectory = time_plan(p.plan, options, {}, nullptr);
    return p;
  };
  const auto subset = [&](const std::vector<std::size_t>& which) {
    std::vector<Stroke> c;
    c.reserve(which.size());
    for (const std::size_t i : which) c.push_back(strokes[i]);
    return c;
  };
  AdditiveTime additive;
  {
    OrderStats stats;
    const Planned whole = plan_of(strokes, cost, fast, &stats);
    additive = additive_time_of(whole.plan, whole.trajectory, stats.pen_up_cost);
  }
  const auto plan_seconds = [&](const std::vector<std::size_t>& which) {
    if (!additive.valid()) return plan_of(subset(which), cost, fast, nullptr).trajectory.duration();
    OrderStats stats;
    order_strokes(subset(which), home, cost, fast, &stats);
    return additive.seconds(which, stats.pen_up_cost);
  };
  const std::vector<StrokeImportance> importance = stroke_importance(strokes, frame, options.stroke_ranks);
  const auto fit = [&](double to_arm, TimeBudgetReport* r) {
    return fit_time_budget(
        strokes, importance, budget_s,
        [&](const std::vector<std::size_t>& which) { return plan_seconds(which) * to_arm; }, r);
  };
  TimeBudgetReport first;
  std::vector<Stroke> kept = fit(1.0, &first);
  OrderOptions final_order = order;
  final_order.compute_bound = false;
  final_order.progress = {};
  const Planned probe = plan_of(kept, final_cost, final_order, nullptr);
  const double to_arm = first.fitted_s > 0 ? seconds_on_arm(probe.trajectory, options.profile) / first.fitted_s
                                           : 1.0;  // the arm over the probe
  if (std::abs(to_arm - 1.0) <= 1e-3) {
    if (report) *report = first;
    return kept;
  }
  TimeBudgetReport second;
  kept = fit(to_arm, &second);
  second.probes += first.probes + 1;
  if (report) *report = second;
  return kept;
}

// The order options the plan runs: the asked mode, where the input has it (a raster has no file
// order, an SVG no paper order: each rewrite recorded).
OrderOptions order_options_for(const PlanOptions& options, SketchFormat format, const StageProgress& within,
                               std::vector<std::string>& rewrites) {
  OrderOptions order = options.order;
  order.progress = within;
  if (order.mode == OrderMode::File && format == SketchFormat::Raster) {
    order.mode = OrderMode::Paper;
    rewrites.push_back("order: file -> paper (a raster sketch has no file order: strokes as traced)");
  }
  if (order.mode == OrderMode::Paper && format == SketchFormat::Svg) {
    order.mode = OrderMode::File;
    rewrites.push_back("order: paper -> file (an SVG's paths are ordered as the file has them)");
  }
  return order;
}

// The rewrite the order search made on its own: Time solved exactly when small. (The timing's
// fallback to trapezoids is recorded where it happens, in time_plan.)
void record_mode_rewrites(const OrderOptions& order, PlanOutcome& out) {
  if (order.mode == OrderMode::Time && out.order.exact)
    out.mode_rewrites.push_back("order: time -> exact (" + std::to_string(out.order.strokes) + " strokes, at most " +
                                std::to_string(order.exact_up_to) + ": solved exactly)");
}

}  // namespace

std::string to_string(SketchFormat format) { return format == SketchFormat::Svg ? "svg" : "raster"; }

bool looks_like_svg(const std::string& path) {
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".svg") return true;
  std::ifstream in(path, std::ios::binary);
  std::string head(256, '\0');
  in.read(head.data(), 256);
  head.resize(static_cast<std::size_t>(in.gcount()));
  const auto first = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  return first != std::string::npos && head[first] == '<' && head.find("svg") != std::string::npos;
}

// Refuses, before ordering, a set of strokes too large for the stated limits.
static void check_stroke_limits(const std::vector<Stroke>& strokes, const InputLimits& limits) {
  if (strokes.size() > limits.max_strokes) throw limit_exceeded("strokes", strokes.size(), limits.max_strokes);
  std::size_t points = 0;
  for (const Stroke& s : strokes) points += s.points.size();
  if (points > limits.max_points) throw limit_exceeded("stroke points", points, limits.max_points);
}

SketchStrokes extract_sketch_strokes(const PlanOptions& options, const ProgressFn& progress,
                                     const StageProgress& within) {
  SketchStrokes out;
  StageClock clock(out.runtime_ms, progress, plan_stages(input_format(options), options));
  const Workcell cell(options.profile);
  const double W = cell.paper_width_mm(), H = cell.paper_height_mm();
  if (input_format(options) == SketchFormat::Svg) {
    out.format = SketchFormat::Svg;
    out.strokes = clock.run("read", [&] { return fit_svg_to_paper(read_svg(options.input), W, H); });
    if (out.strokes.empty()) out.warnings.push_back("the SVG has no drawable paths; the plan is empty");
  } else {
    out.format = SketchFormat::Raster;
    out.on_paper = clock.run("read", [&] {
      const cv::Mat gray = options.raster.empty()
                               ? read_gray_image(options.input, {options.max_megapixels, options.threshold})
                               : options.raster;
      return fit_to_paper(ink_mask(gray, options.threshold), W, H);
    });
    const SketchRaster& sketch = out.on_paper;
    const int ink = cv::countNonZero(sketch.ink);
    out.sketch = {sketch.ink.cols, sketch.ink.rows, sketch.mm_per_px, double(ink) / double(sketch.ink.total())};
    if (out.sketch.ink_fraction >= 0.995)
      throw InputError("'" + options.input + "': the sketch is all ink (black everywhere at threshold " +
                       std::to_string(options.threshold) + "); is it inverted?");
    if (ink == 0)
      out.warnings.push_back("the sketch has no ink at threshold " + std::to_string(options.threshold) +
                             "; the plan is empty");
    else if (out.sketch.ink_fraction > 0.5)
      out.warnings.push_back("more than half of the sketch is ink; is it inverted?");
    StrokeExtractorOptions extraction = options.extraction;
    extraction.pen_width_mm = options.profile.pen_width_mm;
    if (options.simplify_mm >= 0) extraction.tracer.simplify_px = options.simplify_mm / sketch.mm_per_px;
    extraction.progress = within;
    out.strokes = clock.run("extract", [&] { return extract_strokes(sketch, extraction, &out.extraction); });
    out.cleanup = clock.run("cleanup", [&] {
      // The facial features' lines lie close and parallel by nature (the lips, an eye's lids) and
      // curve tightly: drawn as traced.
      KeepAsTraced feature;
      if (!options.stroke_ranks.empty())
        feature = [&](const Stroke& s) { return stroke_rank(s, sketch, options.stroke_ranks) == StrokeRank::Feature; };
      return clean_up_strokes(out.strokes, options.profile.pen_width_mm, options.cleanup, feature);
    });
    out.short_strokes_dropped = drop_short_strokes(out.strokes, options.min_stroke_mm);
    if (options.measure_fidelity) {
      // Against the sketch as given, before specks were dropped: what the drawing loses counts.
      out.fidelity = measure_fidelity(sketch, out.strokes, options.profile.pen_width_mm);
      out.fidelity->overlay.release();
    }
  }
  return out;
}

PlanOutcome order_and_time_strokes(SketchStrokes extracted, const PlanOptions& options, const ProgressFn& progress,
                                   const StageProgress& within) {
  PlanOutcome out;
  out.format = extracted.format;
  out.sketch = extracted.sketch;
  out.extraction = extracted.extraction;
  out.cleanup = extracted.cleanup;
  out.short_strokes_dropped = extracted.short_strokes_dropped;
  out.fidelity = std::move(extracted.fidelity);
  out.warnings = std::move(extracted.warnings);
  out.runtime_ms = std::move(extracted.runtime_ms);
  StageClock clock(out.runtime_ms, progress, plan_stages(out.format, options));
  const Workcell cell(options.profile);
  std::vector<Stroke> strokes = std::move(extracted.strokes);
  std::optional<SketchRaster> frame;
  if (out.format == SketchFormat::Raster) frame = std::move(extracted.on_paper);
  check_stroke_limits(strokes, kInputLimits);
  try {
    validate_strokes(strokes, std::make_pair(Vec2(0, 0), Vec2(cell.paper_width_mm(), cell.paper_height_mm())));
  } catch (const std::invalid_argument& e) {
    throw InputError("'" + options.input + "': " + e.what());
  }
  const OrderOptions order = order_options_for(options, out.format, within, out.mode_rewrites);
  const bool optimal = options.timing == TimingMode::Optimal;
  const PenUpTimeCost cost(options.profile, true, optimal);  // the move time the timing stage will spend
  // The order minimizes what the arm spends between strokes: firmware 4.x's own time for the pen-up
  // moves as written, where that model covers the profile; the timing stage's move time otherwise.
  // (The time budget's probes keep the latter: they add it to the plan's own drawing times.)
  std::optional<FirmwarePenUpCost> board_cost;
  if (FirmwarePenUpCost::applies_to(options.profile)) board_cost.emplace(options.profile);
  const MoveCost& order_cost = board_cost ? static_cast<const MoveCost&>(*board_cost) : cost;
  const auto plan_strokes = [&](std::vector<Stroke> s) {
    out.plan = clock.run(
        "order", [&] { return order_strokes(std::move(s), cell.home_on_paper(), order_cost, order, &out.order); });
    out.routing = clock.run("route", [&] { return route_pen_up_moves(out.plan, options.profile); });
    out.trajectory =
        clock.run("time", [&] { return time_plan(out.plan, options, within, &out.warnings, &out.mode_rewrites); });
  };
  if (options.time_budget_s <= 0) {
    plan_strokes(std::move(strokes));
  } else {
    // The probes are fast plans (greedy order, the plan's own time). The budget holds for the time on
    // the arm of the final plan; when that is over, the probes aim lower by the overshoot and below
    // the set just tried, so each retry keeps fewer strokes (five tries at most).
    const std::vector<Stroke> all = std::move(strokes);
    double aim_s = options.time_budget_s;
    for (int attempt = 0; attempt < 5; ++attempt) {
      TimeBudgetReport report;
      std::vector<Stroke> kept;
      try {
        kept = clock.run("budget", [&] {
          return strokes_within_budget(all, frame, options, order, cost, order_cost, cell.home_on_paper(), aim_s,
                                       &report);
        });
      } catch (const LimitError&) {
        if (attempt == 0) throw;
        break;  // aiming lower left too little: the last plan stands, over the budget (warned below)
      }
      report.budget_s = options.time_budget_s;
      out.budget = report;
      plan_strokes(std::move(kept));
      out.budget->planned_s = out.trajectory.duration();
      out.budget->on_arm_s = clock.run("budget check", [&] {
        out.gcode = trajectory_to_gcode(out.trajectory, options.profile);  // written once: the write stage reuses it
        return seconds_on_board(out.gcode, options.profile).value_or(out.trajectory.duration());
      });
      if (out.budget->on_arm_s <= options.time_budget_s || out.budget->strokes_kept == out.budget->essential) break;
      aim_s = std::min(aim_s * options.time_budget_s / out.budget->on_arm_s * 0.99, out.budget->fitted_s * 0.999);
    }
    // Fidelity (when asked) is of what is drawn: the kept strokes, against the whole sketch.
    if (out.fidelity && frame && out.budget->strokes_dropped > 0) {
      out.budget->f_full = out.fidelity->f_score;
      out.fidelity = measure_fidelity(*frame, out.plan.strokes, options.profile.pen_width_mm);
      out.fidelity->overlay.release();
    }
    if (out.fidelity) {
      out.budget->f_kept = out.fidelity->f_score;
      if (out.budget->f_full < 0) out.budget->f_full = out.fidelity->f_score;  // nothing was dropped
    }
    if (out.budget->on_arm_s > options.time_budget_s) {
      out.warnings.push_back("the drawing takes " + std::to_string(out.budget->on_arm_s) +
                             " s on the arm, over the time budget of " + std::to_string(options.time_budget_s) + " s");
    }
  }
  record_mode_rewrites(order, out);
  out.limit_issues = clock.run("check", [&] {
    auto issues = solve_joint_angles(out.trajectory, UarmKinematics(options.profile));
    SafetyOptions safety;
    safety.progress = within;
    out.safety = check_trajectory_safety(out.trajectory, options.profile, safety);
    return issues;
  });
  return out;
}

SketchFormat input_format(const PlanOptions& options) {
  return options.raster.empty() && looks_like_svg(options.input) ? SketchFormat::Svg : SketchFormat::Raster;
}

std::vector<std::string> plan_stages(SketchFormat format, const PlanOptions& options) {
  std::vector<std::string> stages{"read"};
  if (format == SketchFormat::Raster) stages.insert(stages.end(), {"extract", "cleanup"});
  const bool budget = options.time_budget_s > 0;
  if (budget) stages.emplace_back("budget");
  stages.insert(stages.end(), {"order", "route", "time"});
  if (budget) stages.emplace_back("budget check");
  stages.emplace_back("check");
  return stages;
}

PlanOutcome run_plan_pipeline(const PlanOptions& options, const ProgressFn& progress, const StageProgress& within) {
  return order_and_time_strokes(extract_sketch_strokes(options, progress, within), options, progress, within);
}

}  // namespace aisketch
