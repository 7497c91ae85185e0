// The `plan` job as a library call, in two halves: extract (sketch, raster or SVG → strokes on the
// paper) and order-and-time (strokes → ordered, routed, timed and checked trajectory). `plan` and
// `draw` run both; `strokes` runs the first alone, so it shows exactly the strokes `plan` draws.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "apps/pipeline/time_budget.hpp"
#include "core/input_limits.hpp"
#include "core/path_tolerance.hpp"
#include "core/plan.hpp"
#include "core/progress.hpp"
#include "core/sketch_raster.hpp"
#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/trajectory_limits.hpp"
#include "planning/fidelity.hpp"
#include "planning/pen_up_router.hpp"
#include "planning/stroke_cleanup.hpp"
#include "planning/stroke_extractor.hpp"
#include "robot/motion/safety_check.hpp"
#include "robot/motion/trajectory_json.hpp"
#include "solvers/stroke_order.hpp"
#include "solvers/timing_mode.hpp"

namespace aisketch {

struct PlanOptions {
  std::string input;  // a path, or only a name for reports when `raster` is given
  cv::Mat raster;     // a gray raster sketch already in memory (from `draw`); read from `input` when empty
  RobotProfile profile;
  double threshold = 0.5;  // ink where gray < threshold (the paper binarizes at 0.5)
  double max_megapixels = kInputLimits.max_megapixels;
  // Raster sketches only. Its pen_width_mm is replaced by the profile's pen width.
  StrokeExtractorOptions extraction;
  double simplify_mm =
      -1.0;  // when ≥ 0, the simplification tolerance in paper mm (overrides extraction.tracer.simplify_px)
  double min_stroke_mm = 0.0;  // strokes shorter than this are dropped
  // Raster sketches only: double-line merging and gap bridging after extraction (planning/stroke_cleanup.hpp).
  StrokeCleanupOptions cleanup;
  bool measure_fidelity = false;
  OrderOptions order;
  TimingMode timing = kDefaultTiming;
  double sample_period_s = 0.02;
  double corner_deviation_mm = kDefaultPathToleranceMm;
  TrajectoryDetail trajectory = kDefaultTrajectoryDetail;  // what trajectory.json keeps
  // > 0: the least important strokes are dropped until the drawing fits this many seconds on the arm
  // (apps/pipeline/time_budget.hpp); a budget the facial features alone exceed is a LimitError.
  double time_budget_s = 0.0;
  // What each sketch pixel draws, as planning/stroke_importance.hpp's StrokeRank (CV_8UC1, the raster's
  // size; `draw` derives it from the face parsing). Empty: length and position decide what goes first.
  cv::Mat stroke_ranks;
};

enum class SketchFormat { Raster, Svg };
std::string to_string(SketchFormat format);  // "raster", "svg"

struct SketchInfo {
  int width_px = 0, height_px = 0;
  double mm_per_px = 0.0, ink_fraction = 0.0;
};

using ProgressFn = std::function<void(const std::string& stage)>;
using StageTimes = std::vector<std::pair<std::string, double>>;  // ms per stage, in order

// The first half's result.
struct SketchStrokes {
  SketchFormat format = SketchFormat::Raster;
  SketchInfo sketch;      // raster inputs only
  SketchRaster on_paper;  // raster inputs: the binarized sketch on the paper, before specks were dropped
  std::vector<Stroke> strokes;
  ExtractionStats extraction;
  StrokeCleanupStats cleanup;
  int short_strokes_dropped = 0;
  std::optional<Fidelity> fidelity;  // of the strokes against `on_paper` (when asked; no overlay)
  std::vector<std::string> warnings;
  StageTimes runtime_ms;  // "read", "extract"
};

struct PlanOutcome {
  SketchFormat format = SketchFormat::Raster;
  SketchInfo sketch;  // raster inputs only
  Plan plan;
  Trajectory trajectory;
  OrderStats order;
  RouterStats routing;
  int short_strokes_dropped = 0;
  ExtractionStats extraction;  // its specks_removed counts the one speck filter
  StrokeCleanupStats cleanup;
  std::optional<Fidelity> fidelity;        // of the extracted strokes against the sketch (raster inputs, when asked)
  std::optional<TimeBudgetReport> budget;  // when a time budget was asked for
  std::string
      gcode;  // the G-code of `trajectory` where a stage already wrote it (the budget's check on the arm); else empty
  std::vector<LimitIssue> limit_issues;
  SafetyReport safety;
  std::vector<std::string> warnings;
  // Every mode the pipeline ran otherwise than asked, and why ("order: file -> paper: …"); report.json's
  // mode_rewrites.
  std::vector<std::string> mode_rewrites;
  StageTimes runtime_ms;
};

// Throws InputError for unusable input and LimitError for input past core/input_limits.hpp.
SketchStrokes extract_sketch_strokes(const PlanOptions& options, const ProgressFn& progress = {},
                                     const StageProgress& within = {});

// The robot's limit violations are reported in the outcome, not thrown. `within` hears the counts
// inside the long stages (and may throw Interrupted).
PlanOutcome order_and_time_strokes(SketchStrokes extracted, const PlanOptions& options, const ProgressFn& progress = {},
                                   const StageProgress& within = {});

// What the pipeline plans from: the raster handed over in options.raster, else the input file (an SVG
// by its name or its first bytes, else an image).
SketchFormat input_format(const PlanOptions& options);

// The stages run_plan_pipeline runs for such input, declared in their order: read, extract and cleanup
// (rasters only), budget (with a time budget), order, route, time, budget check (with a budget), check.
// The time budget's retries run budget … budget check again; the pipeline announces no stage it has
// not declared (std::logic_error: a bug), so progress is counted from this list.
std::vector<std::string> plan_stages(SketchFormat format, const PlanOptions& options);

// Both halves. `progress` hears each stage's name as it starts.
PlanOutcome run_plan_pipeline(const PlanOptions& options, const ProgressFn& progress = {},
                              const StageProgress& within = {});

bool looks_like_svg(const std::string& path);

}  // namespace aisketch
