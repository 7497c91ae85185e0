#include "robot/uarm_gcode.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "robot/feedrate.hpp"

namespace aisketch {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  std::string s = os.str();
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

class LineWriter {
 public:
  explicit LineWriter(const GcodeSettings& g) : g_(g) {}
  void comment(const std::string& text) { out_ << "; " << text << '\n'; }
  void command(const std::string& body) {
    const std::string line = "#" + std::to_string(id_++) + " " + body;
    const auto chars = std::count_if(line.begin(), line.end(), [](char c) { return c != ' '; });
    if (chars > g_.max_line_chars)
      throw std::runtime_error("G-code line '" + line + "' is longer than the firmware's " + std::to_string(g_.max_line_chars) + " characters");
    out_ << line << '\n';
  }
  std::string str() const { return out_.str(); }

 private:
  const GcodeSettings& g_;
  std::ostringstream out_;
  int id_ = 1;
};

}  // namespace

std::string trajectory_to_uarm_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const GcodeSettings& g = profile.gcode;
  LineWriter w(g);
  w.comment("AiSketch drawing for " + profile.name + "; " + std::to_string(trajectory.samples.size()) + " samples, " +
            fixed(trajectory.duration(), 2) + " s planned");
  w.comment("F is firmware 4.x joint speed: units of " + fixed(g.joint_unit_deg, 2) + " deg per minute, at most " + fixed(g.max_feedrate, 0));
  w.command("M2400 S" + std::to_string(g.work_mode));
  double peak = 0.0;  // deg/s on the current segment
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    const TrajectorySample& s = trajectory.samples[i];
    if (i > 0) {
      const TrajectorySample& p = trajectory.samples[i - 1];
      const double dt = s.t - p.t;
      if (dt > 0)
        for (int j = 0; j < 3; ++j) peak = std::max(peak, std::abs(s.joints_deg[j] - p.joints_deg[j]) / dt);
    }
    if (!s.waypoint) continue;
    const double f = i == 0 ? g.max_feedrate : feedrate_for_joint_speed(peak, g);
    w.command("G1 X" + fixed(s.tool_mm.x(), 2) + " Y" + fixed(s.tool_mm.y(), 2) + " Z" + fixed(s.tool_mm.z(), 2) + " F" + fixed(f, 2));
    peak = 0.0;
  }
  return w.str();
}

}  // namespace aisketch
