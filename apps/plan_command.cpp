#include "apps/plan_command.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "apps/command_guard.hpp"
#include "apps/data_paths.hpp"
#include "apps/exit_codes.hpp"
#include "apps/output_dir.hpp"
#include "apps/plan_report.hpp"
#include "kinematics/json_fields.hpp"
#include "kinematics/workcell.hpp"
#include "core/input_error.hpp"
#include "planning/stroke_renderer.hpp"
#include "planning/svg_writer.hpp"
#include "robot/trajectory_json.hpp"
#include "robot/uarm_gcode.hpp"

namespace aisketch {

namespace {

struct PlanArgs {
  std::string input, outdir, robot = "uarm_swift_pro_v4";
  double threshold = 0.5, sample_period_s = 0.02, preview_px_per_mm = 5.0, simplify_px = 0.5;
  std::string order = "time", timing = "optimal", extractor = "thinning";
  double corner_deviation_mm = 0.1;
  double order_time_ms = 200.0;
  uint32_t seed = 1;
  bool json = false, quiet = false;
};

std::string encode_png(const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("cannot encode preview.png");
  return std::string(buf.begin(), buf.end());
}

int run_plan(const PlanArgs& a) {
  auto say = [&](const std::string& line) {
    if (!a.quiet) std::cerr << line << std::endl;
  };
  PlanOptions options;
  options.input = a.input;
  options.threshold = a.threshold;
  options.sample_period_s = a.sample_period_s;
  options.tracer.simplify_px = a.simplify_px;
  if (a.extractor != "thinning" && a.extractor != "paper") throw InputError("--extractor must be 'thinning' or 'paper'");
  options.tracer.cover_trails = a.extractor == "thinning";
  try {
    options.order.mode = parse_order_mode(a.order);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  options.order.time_limit_ms = a.order_time_ms;
  options.timing = a.timing;
  options.corner_deviation_mm = a.corner_deviation_mm;
  options.order.seed = a.seed;
  options.profile = load_robot_profile(resolve_robot_profile(a.robot));
  OutputDir out(a.outdir);  // fail on an unwritable folder before the work

  int stage = 0;
  PlanOutcome o = run_plan_pipeline(options, [&](const std::string& name) { say("[" + std::to_string(++stage) + "/6] " + name); });
  for (const auto& w : o.warnings) std::cerr << "warning: " << w << std::endl;

  say("[6/6] write");
  const auto t0 = std::chrono::steady_clock::now();
  const Workcell cell(options.profile);
  const double W = cell.paper_width_mm(), H = cell.paper_height_mm();
  out.write("plan.svg", plan_to_svg(o.plan, W, H, options.profile.pen_width_mm));
  out.write("preview.png", encode_png(render_plan_preview(o.plan, W, H, options.profile.pen_width_mm, a.preview_px_per_mm)));
  const bool within_limits = o.limit_issues.empty() && o.safety.ok();
  if (within_limits) {
    out.write("drawing.gcode", trajectory_to_uarm_gcode(o.trajectory, options.profile));
    out.write("trajectory.json", trajectory_to_json(o.trajectory, options.profile.name));
  }
  o.runtime_ms.emplace_back("write", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  nlohmann::json report = make_plan_report(options, o);
  report["outputs"] = within_limits ? nlohmann::json{"plan.svg", "drawing.gcode", "trajectory.json", "preview.png", "report.json"}
                                    : nlohmann::json{"plan.svg", "preview.png", "report.json"};
  out.write("report.json", report.dump(2) + "\n");
  out.commit();

  if (a.json) std::cout << report.dump(2) << std::endl;
  if (!within_limits && o.limit_issues.empty()) {
    std::cerr << "error: the trajectory fails the safety check at " << o.safety.violations << " points (first: " << o.safety.first.front().describe()
              << "); no G-code written" << std::endl;
    return exit_code::outside_limits;
  }
  if (!within_limits) {
    const LimitIssue& f = o.limit_issues.front();
    std::cerr << "error: the plan leaves the robot's limits at " << o.limit_issues.size() << " samples (first at t=" << f.t << " s, tool ("
              << f.tool_mm.x() << ", " << f.tool_mm.y() << ", " << f.tool_mm.z() << ") mm: " << to_string(f.violation)
              << "); no G-code written" << std::endl;
    return exit_code::outside_limits;
  }
  if (!a.json) {
    const auto& t = report["time_s"];
    std::cout << "planned " << report["strokes"] << " strokes, " << t["total"].get<double>() << " s (drawing " << t["drawing"].get<double>()
              << " s, travel " << t["travel"].get<double>() << " s, lifts " << t["lifts"].get<double>() << " s)\n"
              << "results in " << out.dir().string() << "/ (plan.svg, drawing.gcode, trajectory.json, preview.png, report.json)" << std::endl;
  }
  return exit_code::ok;
}

}  // namespace

void add_plan_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan a drawing from a sketch (PNG/JPEG/BMP/TIFF or SVG of paths)");
  cmd->add_option("SKETCH", args->input, "Raster line drawing or SVG")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder (created if needed)")->required();
  cmd->add_option("--robot", args->robot, "Robot profile: a name under data/robots/ or a JSON path")->capture_default_str();
  cmd->add_option("--threshold", args->threshold, "Ink where gray < threshold (0..1)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--sample-period", args->sample_period_s, "Trajectory sample period in seconds")
      ->check(CLI::Range(0.001, 1.0))->capture_default_str();
  cmd->add_option("--simplify-px", args->simplify_px, "Polyline simplification tolerance in sketch pixels")
      ->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->add_option("--preview-px-per-mm", args->preview_px_per_mm, "Resolution of preview.png")
      ->check(CLI::Range(1.0, 40.0))->capture_default_str();
  cmd->add_option("--order", args->order, "Stroke order: file, paper, greedy, greedy-distance+2opt, time")->capture_default_str();
  cmd->add_option("--order-time-ms", args->order_time_ms, "Time budget of the order search")->check(CLI::Range(0.0, 600000.0))->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the order search")->capture_default_str();
  cmd->add_option("--extractor", args->extractor, "thinning (branches covered by the fewest trails) or paper (one stroke per branch)")
      ->capture_default_str();
  cmd->add_option("--timing", args->timing, "optimal (blended corners, TOPP-RA) or trapezoid (stop at every vertex)")->capture_default_str();
  cmd->add_option("--corner-deviation", args->corner_deviation_mm, "Largest corner blending deviation in mm")
      ->check(CLI::Range(0.0, 2.0))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print report.json to stdout");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_plan(*args); }); });
}

}  // namespace aisketch
