// The `plan` job as a library call: sketch (raster or SVG) → strokes → order → timed, checked trajectory.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/plan.hpp"
#include "core/progress.hpp"
#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/trajectory_limits.hpp"
#include "robot/trajectory_json.hpp"
#include <optional>

#include "robot/trajectory_json.hpp"
#include "planning/fidelity.hpp"
#include "planning/pen_up_router.hpp"
#include "planning/stroke_extractor.hpp"
#include "robot/safety_check.hpp"
#include "solvers/stroke_order.hpp"

namespace aisketch {

struct PlanOptions {
  std::string input;   // a path, or only a name for reports when `raster` is given
  cv::Mat raster;      // a gray raster sketch already in memory (from `draw`); read from `input` when empty
  RobotProfile profile;
  double threshold = 0.5;
  double max_megapixels = 50.0;
  double sample_period_s = 0.02;
  std::string timing = "optimal";   // "optimal" (blended corners + TOPP-RA) or "trapezoid" (stop at every vertex)
  double corner_deviation_mm = 0.1;
  std::string extractor = extractor_methods().front().name;  // planning/stroke_extractor.hpp
  ThinningTracerOptions tracer;
  double simplify_mm = -1.0;   // when ≥ 0, the simplification tolerance in paper mm (overrides tracer.simplify_px)
  int speckle_px = 0;          // ink components below this area (sketch pixels) are dropped
  double min_stroke_mm = 0.0;  // strokes shorter than this are dropped
  double join_reach_brushes = StrokeExtractorOptions{}.join_reach_brushes;  // medial: pen-down joins that save lifts
  double join_off_ink_px = StrokeExtractorOptions{}.join_off_ink_px;
  bool measure_fidelity = false;
  TrajectoryDetail trajectory = kDefaultTrajectoryDetail;  // what trajectory.json keeps
  OrderOptions order;
};

struct SketchInfo {
  int width_px = 0, height_px = 0;
  double mm_per_px = 0.0, ink_fraction = 0.0;
};

struct PlanOutcome {
  std::string input_kind;  // "raster" or "svg"
  SketchInfo sketch;       // raster inputs only
  Plan plan;
  Trajectory trajectory;
  OrderStats order;
  RouterStats routing;
  int specks_removed = 0, short_strokes_dropped = 0;
  ExtractionStats extraction;
  std::optional<Fidelity> fidelity;  // of the extracted strokes against the sketch (raster inputs, when asked)
  std::vector<LimitIssue> limit_issues;
  SafetyReport safety;
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> runtime_ms;  // per stage, in order
};

using ProgressFn = std::function<void(const std::string& stage)>;

// Throws InputError for unusable input and LimitError for input past core/input_limits.hpp; the
// robot's limit violations are reported in the outcome, not thrown. `progress` hears each stage's
// name as it starts, `within` the counts inside the long ones (and may throw Interrupted).
PlanOutcome run_plan_pipeline(const PlanOptions& options, const ProgressFn& progress = {}, const StageProgress& within = {});

bool looks_like_svg(const std::string& path);

}  // namespace aisketch
