#include "apps/pipeline/plan_settings.hpp"

#include "core/input_error.hpp"

namespace aisketch {

namespace {

template <class Parse>
auto parse_as_input(const std::string& value, Parse parse) {
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
}

// The study knobs: --set only (bench, batch, tradeoff, serve), no flag.
void add_study_knobs(std::vector<PlanSetting>& s) {
  using F = PlanFlags;
  s.push_back({"detail", "", &F::detail_mm, 0.0, 10.0, "Simplification tolerance in paper mm (overrides simplify_px)"});
  s.push_back({"min_stroke_mm", "", &F::min_stroke_mm, 0.0, 1000.0, "Strokes shorter than this are dropped (mm)"});
  s.push_back({"speckle_px", "", &F::speckle_px, 0.0, 1e7, "Ink components below this area (sketch px) are dropped"});
  s.push_back({"outline_smooth", "", &F::outline_smooth_px, 0.0, 20.0,
               "medial, skeleton: Gaussian along the ink's outline, sketch px"});
  s.push_back({"bridge_gap", "", &F::bridge_gap_brushes, 0.0, 10.0, "Clean-up: the longest bridge, pen widths"});
  s.push_back({"bridge_turn", "", &F::bridge_turn_deg, 0.0, 90.0,
               "Clean-up: the most a line's end direction may turn onto a bridge, degrees"});
  s.push_back({"merge_apart", "", &F::merge_apart_brushes, 0.0, 5.0,
               "Clean-up: centre lines closer than this are one line drawn twice, pen widths"});
  s.push_back({"merge_inner_run", "", &F::merge_inner_run_mm, 0.0, 1000.0,
               "Clean-up: a doubled stretch inside the shorter line is merged only from this long, mm"});
  s.push_back({"fit_chord_ratio", "", &F::fit_chord_ratio, 0.0, 1.0,
               "Clean-up's fit: a chord may also stray by at most this share of its own length (0: no such limit)"});
}

std::vector<PlanSetting> make_settings() {
  using F = PlanFlags;
  std::vector<PlanSetting> s;
  s.push_back({"robot", "--robot", &F::robot, 0, 0, "Robot profile: a name under data/robots/ or a JSON path"});
  s.push_back({"threshold", "--threshold", &F::threshold, 0.0, 1.0, "Ink where gray < threshold (0..1)"});
  s.push_back({"sample_period",
               "--sample-period",
               &F::sample_period_s,
               0.001,
               1.0,
               "Trajectory sample period in seconds",
               {"sample_period_s"}});
  s.push_back({"simplify_px", "--simplify-px", &F::simplify_px, 0.0, 10.0,
               "Polyline simplification tolerance in sketch pixels"});
  s.push_back(
      {"preview_px_per_mm", "--preview-px-per-mm", &F::preview_px_per_mm, 1.0, 40.0, "Resolution of preview.png"});
  s.push_back({"order", "--order", &F::order, 0, 0, "Stroke order: file, paper, greedy, greedy-distance+2opt, time"});
  s.push_back(
      {"order_time_ms", "--order-time-ms", &F::order_time_ms, 0.0, 600000.0, "Time budget of the order search"});
  s.push_back({"order_stall", "--order-stall", &F::order_stall_kicks, 0.0, 1e6,
               "The order search stops after this many kicks per stroke without a gain (0: it runs to "
               "--order-time-ms)"});
  s.push_back({"seed", "--seed", &F::seed, 0.0, 4294967295.0, "Seed of the order search"});
  s.push_back({"max_kicks", "", &F::max_kicks, -1.0, 1e9,
               "The order search's kicks, fixed (-1: by its time and stall stop), for runs that must repeat exactly"});
  s.push_back({"extractor", "--extractor", &F::extractor, 0, 0, kExtractorHelp});
  s.push_back({"join_reach", "--join-reach", &F::join_reach_brushes, 0.0, 20.0, kJoinReachHelp});
  s.push_back(
      {"join_off_ink", "--join-off-ink", &F::join_off_ink_px, 0.0, 100.0, kJoinOffInkHelp, {"join_off_ink_px"}});
  s.push_back({"cleanup", "--cleanup", &F::cleanup, 0, 0, kCleanupHelp});
  s.push_back({"fit_tolerance", "--fit-tolerance", &F::fit_tolerance_brushes, 0.0, 2.0,
               "Clean-up's fit: how far, in pen widths, a stroke redrawn with fewer vertices may stray from the "
               "traced one (facial features are drawn as traced; 0: no fit)"});
  s.push_back({"timing", "--timing", &F::timing, 0, 0,
               "optimal (blended corners, TOPP-RA) or trapezoid (stop at every vertex)"});
  s.push_back({"trajectory", "--trajectory", &F::trajectory, 0, 0,
               "trajectory.json: full (every sample), waypoints (the line ends only; for huge drawings) or none"});
  s.push_back({"time_budget", "--time-budget", &F::time_budget_s, 0.0, 86400.0,
               "Seconds the drawing may take on the arm: the least important strokes are dropped until it fits "
               "(facial features never; 0: no budget)"});
  s.push_back({"pen_width",
               "--pen-width",
               &F::pen_width_mm,
               0.2,
               5.0,
               "Pen width in mm instead of the profile's (1.2 mm marker; 0.8 mm, or 0.5 mm fineliner: finer eyes, "
               "longer drawings; see docs/data.md)",
               {},
               nullptr,
               false});
  s.push_back({"pen",
               "--pen",
               &F::pen,
               0,
               0,
               "A named pen instead of the profile's: fineliner (0.5 mm), pen (0.8), marker (1.2, the default) or "
               "brush (2); data/pens.json",
               {},
               nullptr,
               false});
  s.push_back({"corner_deviation",
               "--corner-deviation",
               &F::corner_deviation_mm,
               0.0,
               2.0,
               "How far, in mm, the path the arm is sent along may stray from the strokes: corner blending, the "
               "G-code's merged lines and its drawing G0s share it (0: sharp corners)",
               {"corner_deviation_mm"}});
  add_study_knobs(s);
  return s;
}

}  // namespace

template <>
OrderMode parse_plan_mode<OrderMode>(const std::string& name) {
  return parse_as_input(name, parse_order_mode);
}
template <>
TimingMode parse_plan_mode<TimingMode>(const std::string& name) {
  return parse_as_input(name, parse_timing_mode);
}
template <>
ExtractorMethod parse_plan_mode<ExtractorMethod>(const std::string& name) {
  return parse_as_input(name, parse_extractor_method);
}
template <>
CleanupMode parse_plan_mode<CleanupMode>(const std::string& name) {
  return parse_as_input(name, parse_cleanup_mode);
}
template <>
TrajectoryDetail parse_plan_mode<TrajectoryDetail>(const std::string& name) {
  return parse_as_input(name, parse_trajectory_detail);
}

const std::vector<PlanSetting>& plan_settings() {
  static const std::vector<PlanSetting> settings = make_settings();
  return settings;
}

const PlanSetting* find_plan_setting(const std::string& key) {
  for (const PlanSetting& s : plan_settings()) {
    if (s.key == key) return &s;
    for (const std::string& alias : s.aliases)
      if (alias == key) return &s;
  }
  return nullptr;
}

std::string plan_setting_keys() {
  std::string all;
  for (const PlanSetting& s : plan_settings()) all += s.key + ", ";
  return all + "profile.<field>";
}

}  // namespace aisketch
