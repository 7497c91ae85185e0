// The planner's command-line flags, shared by `plan`, `draw` and `batch`, and their translation to
// PlanOptions. The flags and `--set` keys come from one table (apps/pipeline/plan_settings.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "robot/motion/trajectory_json.hpp"
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/plan_pipeline.hpp"

namespace aisketch {

// The --extractor help of every command that extracts strokes.
inline constexpr const char* kJoinReachHelp =
    "medial and skeleton: odd trail ends this close, in pen widths, are joined pen-down along the ink to save a lift "
    "(0: never)";
inline constexpr const char* kJoinOffInkHelp =
    "medial and skeleton: how much of such a join may run off the ink, in sketch pixels (0: none)";

inline constexpr const char* kCleanupHelp =
    "Raster sketches: auto (all for our portraits, whose face parts are known; bridge+fit for a plain sketch, whose "
    "close parallel lines are meant), all (merge doubled lines into their centre line, bridge broken lines, then fit "
    "each stroke with fewer vertices), merge, bridge, fit, bridge+fit or none (the strokes as extracted)";

inline constexpr const char* kExtractorHelp =
    "medial (CGAL segment-Voronoi centre lines as the fewest trails with pen-down joins, black marks filled), skeleton "
    "(the same from "
    "CGAL's straight skeleton), fills (thinned centre lines, tips pulled in, marks filled), thinning (thinned centre "
    "lines, no fills) "
    "or paper (one stroke per thinned branch)";

struct PlanFlags {
  std::string robot = kDefaultRobot;
  double threshold = 0.5, sample_period_s = 0.02, preview_px_per_mm = 5.0, simplify_px = 0.5;
  OrderMode order = OrderOptions{}.mode;
  TimingMode timing = kDefaultTiming;
  ExtractorMethod extractor = kDefaultExtractor;
  double corner_deviation_mm = kDefaultPathToleranceMm;
  double order_time_ms = OrderOptions{}.time_limit_ms;
  double order_stall_kicks = OrderOptions{}.stall_kicks_per_stroke;
  uint32_t seed = 1;
  long max_kicks = -1;
  double detail_mm = -1.0;  // simplification tolerance in paper mm (overrides simplify_px when ≥ 0)
  double min_stroke_mm = 0.0;
  double time_budget_s = 0.0;  // > 0: drop the least important strokes until the drawing fits
  double pen_width_mm = 0.0;   // > 0: the pen's width instead of the profile's (pen.width_mm)
  std::string pen;             // non-empty: a named pen's width instead (data/pens.json); not with pen_width_mm
  int speckle_px = StrokeExtractorOptions{}.speckle_px;
  double join_reach_brushes = StrokeExtractorOptions{}.join_reach_brushes;
  double join_off_ink_px = StrokeExtractorOptions{}.join_off_ink_px;
  double outline_smooth_px =
      MedialAxisOptions{}.outline_smooth_px;  // medial, skeleton: Gaussian along the ink's outline, sketch px
  CleanupMode cleanup = kDefaultCleanup;
  double bridge_gap_brushes = GapBridgeOptions{}.max_gap_brushes;
  double bridge_turn_deg = GapBridgeOptions{}.max_turn_deg;
  double merge_apart_brushes = DoubleLineOptions{}.max_apart_brushes;
  double merge_inner_run_mm = DoubleLineOptions{}.min_inner_run_mm;
  double fit_tolerance_brushes = StrokeCleanupOptions{}.fit_tolerance_brushes;
  double fit_chord_ratio = StrokeCleanupOptions{}.fit_chord_ratio;
  TrajectoryDetail trajectory = kDefaultTrajectoryDetail;  // trajectory.json: full, waypoints or none
  bool measure_fidelity = false;  // fix the order search's kick count for runs that must repeat exactly
  std::vector<std::pair<std::string, std::string>> profile_overrides;  // dotted profile field → value
};

// `--set key=value` for benches and studies: any setting of apps/pipeline/plan_settings.hpp by its key
// (the flag's name without dashes, '-' as '_'; older names as aliases), or any profile field as
// profile.<dotted.path>. Throws InputError naming an unknown key or a bad value.
void apply_setting(PlanFlags& flags, const std::string& key_value);

void add_plan_flags(CLI::App* cmd, PlanFlags& flags);

// Loads the robot profile too; throws InputError / ConfigError naming the bad flag or field.
PlanOptions plan_options_from(const PlanFlags& flags, const std::string& input);

}  // namespace aisketch
