#include "apps/plan_outputs.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "apps/exit_codes.hpp"
#include "apps/plan_report.hpp"
#include "kinematics/workcell.hpp"
#include "planning/stroke_renderer.hpp"
#include "planning/svg_writer.hpp"
#include "robot/trajectory_json.hpp"
#include "robot/uarm_gcode.hpp"

namespace aisketch {

std::string png_bytes(const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw std::runtime_error("cannot encode a PNG image");
  return std::string(buf.begin(), buf.end());
}

PlanFiles write_plan_outputs(OutputDir& out, const PlanOptions& options, PlanOutcome& o, double preview_px_per_mm, const nlohmann::json& extra) {
  const auto t0 = std::chrono::steady_clock::now();
  const Workcell cell(options.profile);
  const double W = cell.paper_width_mm(), H = cell.paper_height_mm();
  PlanFiles files;
  out.write("plan.svg", plan_to_svg(o.plan, W, H, options.profile.pen_width_mm));
  out.write("preview.png", png_bytes(render_plan_preview(o.plan, W, H, options.profile.pen_width_mm, preview_px_per_mm)));
  files.within_limits = o.limit_issues.empty() && o.safety.ok();
  if (files.within_limits) {
    out.write("drawing.gcode", trajectory_to_uarm_gcode(o.trajectory, options.profile));
    out.write("trajectory.json", trajectory_to_json(o.trajectory, options.profile.name));
  }
  o.runtime_ms.emplace_back("write", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  files.report = make_plan_report(options, o);
  nlohmann::json outputs = files.within_limits ? nlohmann::json{"plan.svg", "drawing.gcode", "trajectory.json", "preview.png", "report.json"}
                                               : nlohmann::json{"plan.svg", "preview.png", "report.json"};
  for (const auto& [key, value] : extra.items()) {
    if (key == "outputs") {
      for (const auto& name : value) outputs.push_back(name);
    } else {
      files.report[key] = value;
    }
  }
  files.report["outputs"] = outputs;
  out.write("report.json", files.report.dump(2) + "\n");
  return files;
}

int report_plan_limits(const PlanOutcome& o) {
  if (o.limit_issues.empty() && o.safety.ok()) return exit_code::ok;
  if (o.limit_issues.empty()) {
    std::cerr << "error: the trajectory fails the safety check at " << o.safety.violations << " points (first: " << o.safety.first.front().describe()
              << "); no G-code written" << std::endl;
    return exit_code::outside_limits;
  }
  const LimitIssue& f = o.limit_issues.front();
  std::cerr << "error: the plan leaves the robot's limits at " << o.limit_issues.size() << " samples (first at t=" << f.t << " s, tool ("
            << f.tool_mm.x() << ", " << f.tool_mm.y() << ", " << f.tool_mm.z() << ") mm: " << to_string(f.violation) << "); no G-code written"
            << std::endl;
  return exit_code::outside_limits;
}

std::string plan_summary_line(const nlohmann::json& report) {
  const auto& t = report["time_s"];
  std::ostringstream os;
  os << "planned " << report["strokes"] << " strokes, " << t["total"].get<double>() << " s (drawing " << t["drawing"].get<double>() << " s, travel "
     << t["travel"].get<double>() << " s, lifts " << t["lifts"].get<double>() << " s)";
  return os.str();
}

}  // namespace aisketch
