#include "robot/gcode/grbl_gcode.hpp"

#include <algorithm>

#include "kinematics/workcell.hpp"
#include "robot/gcode/gcode_lines.hpp"

namespace aisketch {

std::string trajectory_to_grbl_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const Workcell cell(profile);
  const bool servo = profile.gcode.pen_command == "m3m5";
  GcodeLineWriter w(false, 0);
  w.comment("AiSketch drawing for a GRBL pen plotter (" + profile.name + " paper); " +
            compact_number(trajectory.duration(), 2) + " s planned on the arm");
  w.command("G21");
  w.command("G90");
  const SegmentPeaks peaks = segment_peaks(trajectory);
  bool pen_down = true;  // unknown at the start: the first move lifts it explicitly
  auto set_pen = [&](bool down, double f) {
    if (down == pen_down) return;
    pen_down = down;
    if (servo)
      w.command(down ? "M3 S" + std::to_string(profile.gcode.servo_down) : "M5");
    else
      w.command(down ? "G1 Z0 F" + compact_number(f, 0) : "G0 Z" + compact_number(profile.pen_lift_mm, 2));
  };
  set_pen(false, 0);
  std::string last_xy;
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    const TrajectorySample& s = trajectory.samples[i];
    if (!s.waypoint) continue;
    const Vec2 uv = cell.robot_to_paper(s.tool_mm);
    const std::string xy = std::string("X")
                               .append(compact_number(uv.x(), 3))
                               .append(" Y")
                               .append(compact_number(cell.paper_height_mm() - uv.y(), 3));
    const double f = std::max(1.0, peaks.tool_mm_s[i] * 60.0);
    if (s.phase == MotionPhase::Draw) {
      set_pen(true, f);
      w.command("G1 " + xy + " F" + compact_number(f, 0));
    } else {
      // Lifts, drops and transit: on a plotter the pen goes up and the carriage moves at rapid speed.
      set_pen(false, f);
      if (xy != last_xy) w.command("G0 " + xy);
    }
    last_xy = xy;
  }
  set_pen(false, 0);
  return w.str();
}

}  // namespace aisketch
