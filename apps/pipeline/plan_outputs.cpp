#include "apps/pipeline/plan_outputs.hpp"

#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <iostream>
#include <sstream>

#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/plan_report.hpp"
#include "kinematics/workcell.hpp"
#include "planning/stroke_renderer.hpp"
#include "io/png_codec.hpp"
#include "io/svg_writer.hpp"
#include "robot/motion/trajectory_json.hpp"
#include "robot/firmware/arm_motion.hpp"
#include "robot/firmware/firmware_time_bound.hpp"
#include "robot/motion/safety_check.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace aisketch {

std::string png_bytes(const cv::Mat& img) { return encode_png(img); }

nlohmann::json firmware_estimate_report(const std::string& gcode, const Trajectory& trajectory,
                                        const RobotProfile& profile, const Plan* plan, Trajectory* arm_motion,
                                        double period_s) {
  if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    return {{"modelled", false}, {"why", "the firmware model covers uarm_swift_pro_4 only"}};
  FirmwareModel board;
  board.cpu = FirmwareCpu::avr();
  board.record_blocks = arm_motion != nullptr;
  auto ideal_run =
      std::async(std::launch::async, [&] { return estimate_firmware_time(gcode, profile, FirmwareModel{}); });
  const FirmwareEstimate est = estimate_firmware_time(gcode, profile, board);
  if (arm_motion) *arm_motion = sample_arm_motion(est, profile, board, period_s);
  std::optional<FirmwareTimeBound> bound;
  const auto bound_t0 = std::chrono::steady_clock::now();
  if (plan) bound = firmware_time_bound(*plan, gcode, profile);
  const double bound_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - bound_t0).count();
  const FirmwareEstimate ideal = ideal_run.get();
  // The k-th motion line is the k-th waypoint: compare the time the plan gives each with the board's.
  std::vector<double> planned;
  double last_t = 0.0;
  for (const TrajectorySample& s : trajectory.samples) {
    if (!s.waypoint) continue;
    planned.push_back(s.t - last_t);
    last_t = s.t;
  }
  struct Diff {
    int line;
    double planned, estimated;
  };
  std::vector<Diff> diffs;
  for (std::size_t k = 0; k < est.line_s.size() && k < planned.size(); ++k)
    diffs.push_back({est.line_no[k], planned[k], est.line_s[k]});
  std::sort(diffs.begin(), diffs.end(),
            [](const Diff& a, const Diff& b) { return a.estimated - a.planned > b.estimated - b.planned; });
  nlohmann::json worst = nlohmann::json::array();
  for (std::size_t k = 0; k < diffs.size() && k < 5; ++k) {
    worst.push_back({{"line", diffs[k].line}, {"planned_s", diffs[k].planned}, {"estimated_s", diffs[k].estimated}});
  }
  nlohmann::json errors = nlohmann::json::array();
  for (const FirmwareError& e : est.errors) errors.push_back({{"line", e.line_no}, {"reply", e.code}, {"why", e.why}});
  const double total = trajectory.duration();
  nlohmann::json lower;
  if (bound) {
    lower = {{"total_s", bound->total_s()},
             {"pen_down_s", bound->pen_down_s},
             {"pen_up_s", bound->pen_up_s},
             {"pen_up_method", bound->pen_up_method},
             {"ratio", bound->total_s() > 0 ? est.total_s / bound->total_s() : 0.0},
             {"runtime_ms", bound_ms}};
  }
  nlohmann::json report = {{"modelled", true},
                           {"model",
                            "firmware 4.10 (Grbl 0.9j): 18-slot look-ahead, G1 in max(10, length*30/F) whole-step "
                            "joint blocks, per-G1 acceleration, "
                            "junction deviation 0.01, ATmega2560 CPU 3.07 ms/line + 4.69 ms/piece"},
                           {"planned_s", total},
                           {"firmware_s", est.total_s},
                           {"ideal_cpu_s", ideal.total_s},
                           {"pen_down_s", est.pen_down_s},
                           {"idle_s", est.idle_s},
                           {"ratio", total > 0 ? est.total_s / total : 0.0},
                           {"blocks", est.blocks},
                           {"lines", est.moves},
                           {"errors", errors},
                           {"largest_excess_lines", worst},
                           {"board_wear",
                            {{"setting_saves", est.board_wear.setting_saves},
                             {"eeprom_byte_writes", est.board_wear.eeprom_byte_writes},
                             {"saves_after_first_move", est.board_wear.saves_after_first_move},
                             {"m204_count", est.board_wear.m204_count},
                             {"m204_outside_documented", est.board_wear.m204_outside_documented},
                             {"g0_accel", profile.firmware_settings.g0_accel.value},
                             {"g0_accel_source", limit_source_name(profile.firmware_settings.g0_accel.source)}}}};
  if (!lower.is_null()) report["lower_bound"] = lower;
  return report;
}

void set_time_on_arm(nlohmann::json& report, const nlohmann::json& firmware) {
  if (!firmware.value("modelled", false)) return;
  report["time_s"]["on_arm"] = firmware["firmware_s"];
  report["time_s"]["on_arm_clock"] = "firmware";
  if (firmware.contains("lower_bound")) report["time_s"]["on_arm_lower_bound"] = firmware["lower_bound"]["total_s"];
}

PlanFiles write_plan_outputs(OutputDir& out, const PlanOptions& options, PlanOutcome& o, double preview_px_per_mm,
                             const nlohmann::json& extra) {
  const auto t0 = std::chrono::steady_clock::now();
  const Workcell cell(options.profile);
  const double W = cell.paper_width_mm(), H = cell.paper_height_mm();
  PlanFiles files;
  files.within_limits = o.limit_issues.empty() && o.safety.ok();
  // The G-code and its firmware estimate (the longest part) on one thread, the pictures on this one.
  struct Written {
    std::string gcode;
    nlohmann::json firmware;
    Trajectory arm;  // the arm's motion (firmware 4.x profiles); empty otherwise
    SafetyReport arm_safety;
  };
  std::future<Written> written;
  if (files.within_limits) {
    written = std::async(std::launch::async, [&] {
      Written w;
      w.gcode = o.gcode.empty() ? trajectory_to_gcode(o.trajectory, options.profile) : o.gcode;
      w.firmware =
          firmware_estimate_report(w.gcode, o.trajectory, options.profile, &o.plan, &w.arm, options.sample_period_s);
      if (!w.arm.samples.empty())
        w.arm_safety = check_trajectory_safety(w.arm, options.profile, arm_motion_safety_options());
      return w;
    });
  }
  out.write("plan.svg", plan_to_svg(o.plan, W, H, options.profile.pen_width_mm));
  files.preview = render_plan_preview(o.plan, W, H, options.profile.pen_width_mm, preview_px_per_mm);
  out.write("preview.png", png_bytes(files.preview));
  // The planner's own trajectory, serialized while the G-code's thread still runs: it is
  // planned_trajectory.json beside the arm's motion, or trajectory.json where there is none.
  std::string planned_json;
  if (files.within_limits && options.trajectory != TrajectoryDetail::none) {
    std::ostringstream os;
    write_trajectory_json(os, o.trajectory, options.profile.name, options.trajectory);
    planned_json = std::move(os).str();
  }
  nlohmann::json firmware;
  std::optional<SafetyReport> arm_safety;
  Written w;
  if (files.within_limits) {
    w = written.get();
    if (!w.arm.samples.empty()) arm_safety = w.arm_safety;
    if (!w.arm.samples.empty() && !w.arm_safety.ok()) {
      // The arm's own motion (its G0s' joint-space paths included) fails where the plan did not:
      // nothing is written for the arm, and the plan's check reports it.
      for (SafetyViolation v : w.arm_safety.first) {
        v.what = "the arm's motion: " + v.what;
        if (o.safety.first.size() < 10) o.safety.first.push_back(v);
      }
      o.safety.violations += w.arm_safety.violations;
      files.within_limits = false;
    }
  }
  if (files.within_limits) {
    // trajectory.json is the motion the arm makes where the firmware model has it; the planner's own
    // trajectory is then planned_trajectory.json.
    const bool arm = !w.arm.samples.empty();
    if (options.trajectory == TrajectoryDetail::none) {
      out.discard("trajectory.json");
      out.discard("planned_trajectory.json");
    } else {
      if (arm) {
        out.write_with("trajectory.json", [&](std::ostream& os) {
          write_trajectory_json(os, w.arm, options.profile.name, options.trajectory);
        });
        out.write("planned_trajectory.json", planned_json);
      } else {
        out.write("trajectory.json", planned_json);
        out.discard("planned_trajectory.json");
      }
    }
    out.write("drawing.gcode", w.gcode);
    firmware = std::move(w.firmware);
  } else {
    out.discard("drawing.gcode");
    out.discard("trajectory.json");
    out.discard("planned_trajectory.json");
  }
  o.runtime_ms.emplace_back("write",
                            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  files.report = make_plan_report(options, o);
  if (!firmware.is_null()) {
    files.report["firmware_estimate"] = firmware;
    set_time_on_arm(files.report, firmware);
  }
  nlohmann::json outputs = files.within_limits
                               ? nlohmann::json{"plan.svg", "drawing.gcode", "preview.png", "report.json"}
                               : nlohmann::json{"plan.svg", "preview.png", "report.json"};
  if (files.within_limits && options.trajectory != TrajectoryDetail::none) {
    outputs.push_back("trajectory.json");
    if (arm_safety) outputs.push_back("planned_trajectory.json");  // the arm's motion is trajectory.json
  }
  files.report["trajectory_clock"] = arm_safety ? "firmware" : "planned";
  if (arm_safety) files.report["safety"]["arm_motion"] = safety_report_json(*arm_safety);
  for (const auto& [key, value] : extra.items()) {
    if (key == "outputs") {
      for (const auto& name : value) outputs.push_back(name);
    } else {
      files.report[key] = value;
    }
  }
  files.report["outputs"] = outputs;
  files.report["data_dir"] = data_dir();
  out.write("report.json", files.report.dump(2) + "\n");
  return files;
}

int report_plan_limits(const PlanOutcome& o) {
  if (o.limit_issues.empty() && o.safety.ok()) return exit_code::ok;
  if (o.limit_issues.empty()) {
    std::cerr << "error: the trajectory fails the safety check at " << o.safety.violations
              << " points (first: " << o.safety.first.front().describe() << "); no G-code written" << std::endl;
    return exit_code::outside_limits;
  }
  const LimitIssue& f = o.limit_issues.front();
  std::cerr << "error: the plan leaves the robot's limits at " << o.limit_issues.size()
            << " samples (first at t=" << f.t << " s, tool (" << f.tool_mm.x() << ", " << f.tool_mm.y() << ", "
            << f.tool_mm.z() << ") mm: " << to_string(f.violation) << "); no G-code written" << std::endl;
  return exit_code::outside_limits;
}

std::string plan_summary_line(const nlohmann::json& report) {
  const auto& t = report["time_s"];
  std::ostringstream os;
  os << "planned " << report["strokes"] << " strokes, ";
  if (t.value("on_arm_clock", "") == "firmware")
    os << t["on_arm"].get<double>() << " s on the arm (firmware 4.10 model); planned ";
  else
    os << "no firmware model for this profile: planned ";
  os << t["planned"].get<double>() << " s (drawing " << t["planned_drawing"].get<double>() << " s, travel "
     << t["planned_travel"].get<double>() << " s, lifts " << t["planned_lifts"].get<double>() << " s)";
  if (report.contains("time_budget")) {
    const auto& b = report["time_budget"];
    os << "; time budget " << b["budget_s"].get<double>() << " s: " << b["strokes_dropped"] << " of "
       << b["strokes_kept"].get<int>() + b["strokes_dropped"].get<int>() << " strokes dropped ("
       << std::lround(b["length_dropped_mm"].get<double>()) << " mm), the full drawing would take "
       << b["full_s"].get<double>() << " s";
  }
  return os.str();
}

}  // namespace aisketch
