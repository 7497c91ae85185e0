#include "apps/plan_flags.hpp"

#include "apps/data_paths.hpp"
#include "core/input_error.hpp"
#include "kinematics/json_fields.hpp"

namespace aisketch {

void add_plan_flags(CLI::App* cmd, PlanFlags& f) {
  cmd->add_option("--robot", f.robot, "Robot profile: a name under data/robots/ or a JSON path")->capture_default_str();
  cmd->add_option("--threshold", f.threshold, "Ink where gray < threshold (0..1)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--sample-period", f.sample_period_s, "Trajectory sample period in seconds")->check(CLI::Range(0.001, 1.0))->capture_default_str();
  cmd->add_option("--simplify-px", f.simplify_px, "Polyline simplification tolerance in sketch pixels")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--preview-px-per-mm", f.preview_px_per_mm, "Resolution of preview.png")->check(CLI::Range(1.0, 40.0))->capture_default_str();
  cmd->add_option("--order", f.order, "Stroke order: file, paper, greedy, greedy-distance+2opt, time")->capture_default_str();
  cmd->add_option("--order-time-ms", f.order_time_ms, "Time budget of the order search")->check(CLI::Range(0.0, 600000.0))->capture_default_str();
  cmd->add_option("--seed", f.seed, "Seed of the order search")->capture_default_str();
  cmd->add_option("--extractor", f.extractor, "thinning (branches covered by the fewest trails) or paper (one stroke per branch)")->capture_default_str();
  cmd->add_option("--timing", f.timing, "optimal (blended corners, TOPP-RA) or trapezoid (stop at every vertex)")->capture_default_str();
  cmd->add_option("--corner-deviation", f.corner_deviation_mm, "Largest corner blending deviation in mm")->check(CLI::Range(0.0, 2.0))->capture_default_str();
}

PlanOptions plan_options_from(const PlanFlags& f, const std::string& input) {
  PlanOptions options;
  options.input = input;
  options.threshold = f.threshold;
  options.sample_period_s = f.sample_period_s;
  options.tracer.simplify_px = f.simplify_px;
  if (f.extractor != "thinning" && f.extractor != "paper") throw InputError("--extractor must be 'thinning' or 'paper'");
  options.tracer.cover_trails = f.extractor == "thinning";
  try {
    options.order.mode = parse_order_mode(f.order);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  options.order.time_limit_ms = f.order_time_ms;
  options.order.seed = f.seed;
  options.timing = f.timing;
  options.corner_deviation_mm = f.corner_deviation_mm;
  options.profile = load_robot_profile(resolve_robot_profile(f.robot));
  return options;
}

}  // namespace aisketch
