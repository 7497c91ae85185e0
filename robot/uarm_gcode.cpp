#include "robot/uarm_gcode.hpp"

#include <algorithm>

#include "robot/feedrate.hpp"
#include "robot/gcode_lines.hpp"

namespace aisketch {

namespace {

std::string xyz(const Vec3& p) {
  return "X" + compact_number(p.x(), 2) + " Y" + compact_number(p.y(), 2) + " Z" + compact_number(p.z(), 2);
}

}  // namespace

std::string trajectory_to_uarm_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const GcodeSettings& g = profile.gcode;
  GcodeLineWriter w(true, g.max_line_chars);
  w.comment("AiSketch drawing for " + profile.name + "; " + std::to_string(trajectory.samples.size()) + " samples, " +
            compact_number(trajectory.duration(), 2) + " s planned");
  w.comment("F is firmware 4.x joint speed: units of " + compact_number(g.joint_unit_deg, 2) + " deg per minute, at most " + compact_number(g.max_feedrate, 0));
  w.command("M2400 S" + std::to_string(g.work_mode));
  const SegmentPeaks peaks = segment_peaks(trajectory);
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    const TrajectorySample& s = trajectory.samples[i];
    if (!s.waypoint) continue;
    const double f = i == 0 ? g.max_feedrate : feedrate_for_joint_speed(peaks.joint_deg_s[i], g);
    w.command("G1 " + xyz(s.tool_mm) + " F" + compact_number(f, 2));
  }
  return w.str();
}

std::string trajectory_to_uarm3_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const GcodeSettings& g = profile.gcode;
  GcodeLineWriter w(true, g.max_line_chars);
  w.comment("AiSketch drawing for " + profile.name + " (firmware 3.x protocol); " + compact_number(trajectory.duration(), 2) + " s planned");
  w.comment("F is the tool speed in mm/min, at most " + compact_number(g.max_feedrate, 0));
  const SegmentPeaks peaks = segment_peaks(trajectory);
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    const TrajectorySample& s = trajectory.samples[i];
    if (!s.waypoint) continue;
    const double f = i == 0 ? g.max_feedrate : std::clamp(peaks.tool_mm_s[i] * 60.0, 1.0, g.max_feedrate);
    w.command("G0 " + xyz(s.tool_mm) + " F" + compact_number(f, 0));
  }
  return w.str();
}

}  // namespace aisketch
