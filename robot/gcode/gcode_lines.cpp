#include "robot/gcode/gcode_lines.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/number_text.hpp"

namespace aisketch {

std::string compact_number(double v, int digits) {
  std::string s;
  append_fixed(s, v, digits);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

SegmentPeaks segment_peaks(const Trajectory& trajectory) {
  SegmentPeaks peaks;
  const auto& s = trajectory.samples;
  peaks.joint_deg_s.assign(s.size(), 0.0);
  peaks.tool_mm_s.assign(s.size(), 0.0);
  double joint = 0.0, tool = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].t - s[i - 1].t;
    if (dt > 0) {
      for (int j = 0; j < 3; ++j)
        joint = std::max(joint, std::abs(s[i].joints_deg[std::size_t(j)] - s[i - 1].joints_deg[std::size_t(j)]) / dt);
      tool = std::max(tool, (s[i].tool_mm - s[i - 1].tool_mm).norm() / dt);
    }
    if (s[i].waypoint) {
      peaks.joint_deg_s[i] = joint;
      peaks.tool_mm_s[i] = tool;
      joint = tool = 0.0;
    }
  }
  return peaks;
}

void GcodeLineWriter::comment(const std::string& text) { out_ << "; " << text << '\n'; }

void GcodeLineWriter::command(const std::string& body) {
  const std::string line = numbered_ ? std::string("#").append(std::to_string(id_++)).append(" ").append(body) : body;
  const auto chars = std::count_if(line.begin(), line.end(), [](char c) { return c != ' '; });
  if (max_chars_ > 0 && chars > max_chars_) {
    throw std::runtime_error("G-code line '" + line + "' is longer than the firmware's " + std::to_string(max_chars_) +
                             " characters");
  }
  out_ << line << '\n';
}

}  // namespace aisketch
