#include "apps/pipeline/plan_flags.hpp"

#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/pen_catalog.hpp"
#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "io/json_fields.hpp"
#include "kinematics/workcell_check.hpp"

#include <regex>

namespace aisketch {

void add_plan_flags(CLI::App* cmd, PlanFlags& f) {
  cmd->add_option("--robot", f.robot, "Robot profile: a name under data/robots/ or a JSON path")->capture_default_str();
  cmd->add_option("--threshold", f.threshold, "Ink where gray < threshold (0..1)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--sample-period", f.sample_period_s, "Trajectory sample period in seconds")
      ->check(CLI::Range(0.001, 1.0))
      ->capture_default_str();
  cmd->add_option("--simplify-px", f.simplify_px, "Polyline simplification tolerance in sketch pixels")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  cmd->add_option("--preview-px-per-mm", f.preview_px_per_mm, "Resolution of preview.png")
      ->check(CLI::Range(1.0, 40.0))
      ->capture_default_str();
  cmd->add_option("--order", f.order, "Stroke order: file, paper, greedy, greedy-distance+2opt, time")
      ->capture_default_str();
  cmd->add_option("--order-time-ms", f.order_time_ms, "Time budget of the order search")
      ->check(CLI::Range(0.0, 600000.0))
      ->capture_default_str();
  cmd->add_option(
         "--order-stall", f.order_stall_kicks,
         "The order search stops after this many kicks per stroke without a gain (0: it runs to --order-time-ms)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--seed", f.seed, "Seed of the order search")->capture_default_str();
  cmd->add_option("--extractor", f.extractor, kExtractorHelp)->capture_default_str();
  cmd->add_option("--join-reach", f.join_reach_brushes, kJoinReachHelp)
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_option("--join-off-ink", f.join_off_ink_px, kJoinOffInkHelp)
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--cleanup", f.cleanup, kCleanupHelp)->capture_default_str();
  cmd->add_option("--fit-tolerance", f.fit_tolerance_brushes,
                  "Clean-up's fit: how far, in pen widths, a stroke redrawn with fewer vertices may stray from the "
                  "traced one (facial features "
                  "are drawn as traced; 0: no fit)")
      ->check(CLI::Range(0.0, 2.0))
      ->capture_default_str();
  cmd->add_option("--timing", f.timing, "optimal (blended corners, TOPP-RA) or trapezoid (stop at every vertex)")
      ->capture_default_str();
  cmd->add_option(
         "--trajectory", f.trajectory,
         "trajectory.json: full (every sample), waypoints (the G-code's points only; for huge drawings) or none")
      ->capture_default_str();
  cmd->add_option("--time-budget", f.time_budget_s,
                  "Seconds the drawing may take on the arm: the least important strokes are dropped until it fits "
                  "(facial features never; "
                  "0: no budget)")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_option("--pen-width", f.pen_width_mm,
                  "Pen width in mm instead of the profile's (1.2 mm marker; 0.8 mm, or 0.5 mm fineliner: finer eyes, "
                  "longer drawings; see docs/data.md)")
      ->check(CLI::Range(0.2, 5.0));
  cmd->add_option("--pen", f.pen,
                  "A named pen instead of the profile's: fineliner (0.5 mm), pen (0.8), marker (1.2, the default) or "
                  "brush (2); data/pens.json");
  cmd->add_option("--corner-deviation", f.corner_deviation_mm,
                  "How far, in mm, the path the arm is sent along may stray from the strokes: corner blending, the "
                  "G-code's merged lines and its drawing G0s share it (0: sharp corners)")
      ->check(CLI::Range(0.0, 2.0))
      ->capture_default_str();
}

CleanupMode parse_cleanup_flag(const std::string& mode) {
  try {
    return parse_cleanup_mode(mode);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
}

ExtractorMethod parse_extractor_flag(const std::string& method) {
  try {
    return parse_extractor_method(method);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
}

PlanOptions plan_options_from(const PlanFlags& f, const std::string& input) {
  PlanOptions options;
  options.input = input;
  options.threshold = f.threshold;
  options.sample_period_s = f.sample_period_s;
  options.extraction.tracer.simplify_px = f.simplify_px;
  options.extraction.method = parse_extractor_flag(f.extractor);
  try {
    options.order.mode = parse_order_mode(f.order);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
  options.order.time_limit_ms = f.order_time_ms;
  options.order.seed = f.seed;
  try {
    options.timing = parse_timing_mode(f.timing);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
  options.corner_deviation_mm = f.corner_deviation_mm;
  options.order.max_kicks = f.max_kicks;
  options.order.stall_kicks_per_stroke = f.order_stall_kicks;
  options.simplify_mm = f.detail_mm;
  options.min_stroke_mm = f.min_stroke_mm;
  options.time_budget_s = f.time_budget_s;
  options.extraction.speckle_px = f.speckle_px;
  options.extraction.join_reach_brushes = f.join_reach_brushes;
  options.extraction.join_off_ink_px = f.join_off_ink_px;
  options.extraction.medial.outline_smooth_px = f.outline_smooth_px;
  options.cleanup.mode = parse_cleanup_flag(f.cleanup);
  options.cleanup.bridge.max_gap_brushes = f.bridge_gap_brushes;
  options.cleanup.bridge.max_turn_deg = f.bridge_turn_deg;
  options.cleanup.merge.max_apart_brushes = f.merge_apart_brushes;
  options.cleanup.merge.min_inner_run_mm = f.merge_inner_run_mm;
  options.cleanup.fit_tolerance_brushes = f.fit_tolerance_brushes;
  options.cleanup.fit_chord_ratio = f.fit_chord_ratio;
  options.measure_fidelity = f.measure_fidelity;
  try {
    options.trajectory = parse_trajectory_detail(f.trajectory);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
  const std::string path = resolve_robot_profile(f.robot);
  std::vector<std::pair<std::string, std::string>> overrides = f.profile_overrides;
  if (!f.pen.empty() && f.pen_width_mm > 0)
    throw InputError("--pen " + f.pen + " and --pen-width " + std::to_string(f.pen_width_mm) +
                     " name two pens; give one");
  if (f.pen_width_mm > 0) overrides.emplace_back("pen.width_mm", std::to_string(f.pen_width_mm));
  if (!f.pen.empty())
    overrides.emplace_back("pen.width_mm",
                           std::to_string(find_pen(load_pen_catalog(pen_catalog_path()), f.pen).width_mm));
  if (overrides.empty()) {
    options.profile = load_robot_profile(path);
    return options;
  }
  nlohmann::json j = read_json_file(path);
  for (const auto& [key, value] : overrides) {
    nlohmann::json::json_pointer ptr("/" + std::regex_replace(key, std::regex("\\."), "/"));
    if (!j.contains(ptr)) throw InputError("--set profile." + key + ": the profile has no field '" + key + "'");
    nlohmann::json& slot = j[ptr];
    try {
      slot = slot.is_number() ? nlohmann::json(std::stod(value)) : nlohmann::json(value);
    } catch (const std::exception&) {
      throw InputError("--set profile." + key + "=" + value + ": not a number");
    }
  }
  try {
    options.profile = robot_profile_from_json(j);
    validate_workcell(options.profile);
  } catch (const ConfigError& e) {
    throw InputError(std::string("--set: ") + e.what());
  }
  return options;
}

void apply_setting(PlanFlags& f, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set '" + kv + "': expected key=value");
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  auto number = [&](double lo, double hi) {
    const std::optional<double> parsed = parse_number(value);
    if (!parsed) throw InputError("--set " + key + "=" + value + ": not a number");
    const double v = *parsed;
    if (!(v >= lo && v <= hi))
      throw InputError("--set " + key + "=" + value + ": outside " + std::to_string(lo) + "…" + std::to_string(hi));
    return v;
  };
  if (key.rfind("profile.", 0) == 0)
    f.profile_overrides.emplace_back(key.substr(8), value);
  else if (key == "threshold")
    f.threshold = number(0, 1);
  else if (key == "simplify_px")
    f.simplify_px = number(0, 10);
  else if (key == "sample_period_s")
    f.sample_period_s = number(0.001, 1);
  else if (key == "order_time_ms")
    f.order_time_ms = number(0, 600000);
  else if (key == "corner_deviation_mm")
    f.corner_deviation_mm = number(0, 2);
  else if (key == "seed")
    f.seed = uint32_t(number(0, 4294967295.0));
  else if (key == "max_kicks")
    f.max_kicks = long(number(-1, 1e9));
  else if (key == "order_stall")
    f.order_stall_kicks = number(0, 1e6);
  else if (key == "pen_width")
    f.pen_width_mm = number(0.2, 5.0);
  else if (key == "pen")
    f.pen = value;
  else if (key == "detail")
    f.detail_mm = number(0, 10);
  else if (key == "min_stroke_mm")
    f.min_stroke_mm = number(0, 1000);
  else if (key == "time_budget")
    f.time_budget_s = number(0, 86400);
  else if (key == "speckle_px")
    f.speckle_px = int(number(0, 1e7));
  else if (key == "join_reach")
    f.join_reach_brushes = number(0, 20);
  else if (key == "join_off_ink_px")
    f.join_off_ink_px = number(0, 100);
  else if (key == "outline_smooth")
    f.outline_smooth_px = number(0, 20);
  else if (key == "order")
    f.order = value;
  else if (key == "timing")
    f.timing = value;
  else if (key == "extractor")
    f.extractor = value;
  else if (key == "cleanup")
    f.cleanup = value;
  else if (key == "bridge_gap")
    f.bridge_gap_brushes = number(0, 10);
  else if (key == "bridge_turn")
    f.bridge_turn_deg = number(0, 90);
  else if (key == "merge_apart")
    f.merge_apart_brushes = number(0, 5);
  else if (key == "merge_inner_run")
    f.merge_inner_run_mm = number(0, 1000);
  else if (key == "fit_tolerance")
    f.fit_tolerance_brushes = number(0, 2);
  else if (key == "fit_chord_ratio")
    f.fit_chord_ratio = number(0, 1);
  else if (key == "robot")
    f.robot = value;
  else if (key == "trajectory")
    f.trajectory = value;
  else
    throw InputError("--set: unknown key '" + key +
                     "' (threshold, simplify_px, sample_period_s, order, order_time_ms, order_stall, seed, max_kicks, "
                     "timing, extractor, corner_deviation_mm, robot, trajectory, time_budget, pen_width, pen, detail, "
                     "min_stroke_mm, speckle_px, join_reach, join_off_ink_px, outline_smooth, cleanup, bridge_gap, "
                     "bridge_turn, merge_apart, merge_inner_run, fit_tolerance, fit_chord_ratio, profile.<field>)");
}

}  // namespace aisketch
