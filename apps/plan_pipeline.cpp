#include "apps/plan_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>

#include <opencv2/core.hpp>

#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "core/input_error.hpp"
#include "core/input_limits.hpp"
#include "planning/raster_input.hpp"
#include "planning/stroke_filters.hpp"
#include "planning/svg_reader.hpp"
#include "solvers/optimal_timing.hpp"
#include "solvers/trapezoid_timing.hpp"

namespace aisketch {

namespace {

class StageClock {
 public:
  StageClock(std::vector<std::pair<std::string, double>>& out, const ProgressFn& progress) : out_(out), progress_(progress) {}
  template <class F>
  auto run(const std::string& name, F&& f) {
    if (progress_) progress_(name);
    const auto t0 = std::chrono::steady_clock::now();
    auto result = f();
    out_.emplace_back(name, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    return result;
  }

 private:
  std::vector<std::pair<std::string, double>>& out_;
  const ProgressFn& progress_;
};

}  // namespace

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

PlanOutcome run_plan_pipeline(const PlanOptions& options, const ProgressFn& progress, const StageProgress& within) {
  if (options.timing != "optimal" && options.timing != "trapezoid") throw InputError("timing must be 'optimal' or 'trapezoid', not '" + options.timing + "'");
  PlanOutcome out;
  StageClock clock(out.runtime_ms, progress);
  const Workcell cell(options.profile);
  const double W = cell.paper_width_mm(), H = cell.paper_height_mm();

  std::vector<Stroke> strokes;
  if (options.raster.empty() && looks_like_svg(options.input)) {
    out.input_kind = "svg";
    strokes = clock.run("read", [&] { return fit_svg_to_paper(read_svg(options.input), W, H); });
    clock.run("extract", [&] { return 0; });
    if (strokes.empty()) out.warnings.push_back("the SVG has no drawable paths; the plan is empty");
  } else {
    out.input_kind = "raster";
    SketchRaster sketch = clock.run("read", [&] {
      const cv::Mat gray = options.raster.empty() ? read_gray_image(options.input, {options.max_megapixels, options.threshold}) : options.raster;
      return fit_to_paper(binarize(gray, options.threshold), W, H);
    });
    const cv::Mat original_ink = options.measure_fidelity && options.speckle_px > 1 ? sketch.ink.clone() : sketch.ink;
    out.specks_removed = remove_specks(sketch.ink, options.speckle_px);
    const int ink = cv::countNonZero(sketch.ink);
    out.sketch = {sketch.ink.cols, sketch.ink.rows, sketch.mm_per_px, double(ink) / double(sketch.ink.total())};
    if (out.sketch.ink_fraction >= 0.995)
      throw InputError("'" + options.input + "': the sketch is all ink (black everywhere at threshold " + std::to_string(options.threshold) +
                       "); is it inverted?");
    if (ink == 0) out.warnings.push_back("the sketch has no ink at threshold " + std::to_string(options.threshold) + "; the plan is empty");
    else if (out.sketch.ink_fraction > 0.5) out.warnings.push_back("more than half of the sketch is ink; is it inverted?");
    ThinningTracerOptions tracer = options.tracer;
    if (options.simplify_mm >= 0) tracer.simplify_px = options.simplify_mm / sketch.mm_per_px;
    StrokeExtractorOptions extractor;
    extractor.method = options.extractor;
    extractor.brush_mm = options.profile.pen_width_mm;
    extractor.tracer = tracer;
    extractor.join_reach_brushes = options.join_reach_brushes;
    extractor.join_off_ink_px = options.join_off_ink_px;
    strokes = clock.run("extract", [&] {
      try {
        return extract_strokes(sketch, extractor, &out.extraction);
      } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
      }
    });
    out.short_strokes_dropped = drop_short_strokes(strokes, options.min_stroke_mm);
    if (options.measure_fidelity) {
      // Against the sketch as given, before specks were dropped: what the drawing loses counts.
      SketchRaster original = sketch;
      original.ink = original_ink;
      out.fidelity = measure_fidelity(original, strokes, options.profile.pen_width_mm);
      out.fidelity->overlay.release();
    }
  }

  check_stroke_limits(strokes, kInputLimits);
  try {
    validate_strokes(strokes, std::make_pair(Vec2(0, 0), Vec2(W, H)));
  } catch (const std::invalid_argument& e) {
    throw InputError("'" + options.input + "': " + e.what());
  }
  OrderOptions order = options.order;
  if (order.mode == OrderMode::File && out.input_kind == "raster") order.mode = OrderMode::Paper;
  if (order.mode == OrderMode::Paper && out.input_kind == "svg") order.mode = OrderMode::File;
  const PenUpTimeCost cost(options.profile, true, options.timing == "optimal");  // the move time the timing stage will spend
  out.plan = clock.run("order", [&] { return order_strokes(std::move(strokes), cell.home_on_paper(), cost, order, &out.order); });
  out.routing = clock.run("route", [&] { return route_pen_up_moves(out.plan, options.profile); });
  out.trajectory = clock.run("time", [&] {
    if (options.timing == "trapezoid") return time_plan_trapezoidal(out.plan, options.profile, TrapezoidTimingOptions{options.sample_period_s});
    OptimalTimingOptions t;
    t.sample_period_s = options.sample_period_s;
    t.max_corner_deviation_mm = options.corner_deviation_mm;
    t.progress = within;
    try {
      return time_plan_optimal(out.plan, options.profile, t);
    } catch (const std::invalid_argument& e) {
      out.warnings.push_back(std::string("optimal timing failed (") + e.what() + "); trapezoidal timing used instead");
      return time_plan_trapezoidal(out.plan, options.profile, TrapezoidTimingOptions{options.sample_period_s});  // the check names the point
    }
  });
  out.limit_issues = clock.run("check", [&] {
    auto issues = solve_joint_angles(out.trajectory, UarmKinematics(options.profile));
    SafetyOptions safety;
    safety.progress = within;
    out.safety = check_trajectory_safety(out.trajectory, options.profile, safety);
    return issues;
  });
  return out;
}

}  // namespace aisketch
