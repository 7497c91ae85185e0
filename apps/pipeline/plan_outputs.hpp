// Writes a plan's files (plan.svg, preview.png, and only within limits drawing.gcode and trajectory.json,
// then report.json) and turns a limit or safety failure into its message and exit code. Shared by
// `plan` and `draw`.
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "apps/pipeline/output_dir.hpp"
#include "apps/pipeline/plan_pipeline.hpp"

namespace aisketch {

std::string png_bytes(const cv::Mat& img);

struct PlanFiles {
  nlohmann::json report;
  cv::Mat preview;  // preview.png's pixels
  bool within_limits = false;
};

// Stages the files in `out` (the caller commits); `extra` is merged into report.json.
PlanFiles write_plan_outputs(OutputDir& out, const PlanOptions& options, PlanOutcome& outcome, double preview_px_per_mm,
                             const nlohmann::json& extra = nlohmann::json::object());

// report.json's "firmware_estimate": the firmware 4.x model's time for the written G-code against the
// planned time, with the lines where the firmware is predicted to take longest beyond the plan, and,
// given the plan, "lower_bound": the least time firmware 4.10 can take for its strokes in any order
// (robot/firmware/firmware_time_bound.hpp), its parts and the estimate's ratio to it.
// arm_motion, when given and the profile has a firmware model: the arm's motion sampled from the same
// run (robot/firmware/arm_motion.hpp) every period_s seconds.
nlohmann::json firmware_estimate_report(const std::string& gcode, const Trajectory& trajectory,
                                        const RobotProfile& profile, const Plan* plan = nullptr,
                                        Trajectory* arm_motion = nullptr, double period_s = 0.02);

// report.json's time_s.on_arm (on_arm_clock "firmware") and time_s.on_arm_lower_bound from a firmware_estimate_report.
void set_time_on_arm(nlohmann::json& report, const nlohmann::json& firmware);

// exit_code::ok within limits; otherwise prints the first violation to stderr and returns outside_limits.
int report_plan_limits(const PlanOutcome& outcome);

// "planned N strokes, F s on the arm (firmware 4.10 model); plan T s (drawing …)".
std::string plan_summary_line(const nlohmann::json& report);

}  // namespace aisketch
