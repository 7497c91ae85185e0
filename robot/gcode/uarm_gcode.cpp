#include "robot/gcode/uarm_gcode.hpp"

#include <algorithm>
#include <cmath>

#include "robot/gcode/feedrate.hpp"
#include "robot/firmware/firmware_feeds.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/gcode/gcode_lines.hpp"
#include "robot/gcode/pen_up_heights.hpp"
#include "robot/firmware/rapid_moves.hpp"

namespace aisketch {

namespace {

std::string xyz(const Vec3& p) {
  return std::string("X")
      .append(compact_number(p.x(), 2))
      .append(" Y")
      .append(compact_number(p.y(), 2))
      .append(" Z")
      .append(compact_number(p.z(), 2));
}

}  // namespace

std::string trajectory_to_uarm_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const GcodeSettings& g = profile.gcode;
  // Merging straight runs and bending drawing G0s take the writer's share of the path tolerance.
  const PathToleranceShares share = share_path_tolerance(trajectory.path_tolerance_mm);
  std::vector<FirmwareMove> moves = firmware_moves(trajectory, share.merge_mm);
  // To the written precision first, so that what is checked below is what the board gets.
  for (FirmwareMove& m : moves) {
    for (int k = 0; k < 3; ++k) m.to[k] = std::round(m.to[k] * 100.0) / 100.0;
  }
  const UarmKinematics arm(profile);
  place_pen_up_hops(moves, arm, profile);
  // Moves go as G0 where their bent path is safe (pen up) or straight enough (pen down); the first move
  // stays a G1, since it starts from wherever the arm is.
  const FirmwareSetup fw = firmware_setup(profile);
  for (std::size_t i = 1; i < moves.size(); ++i) {
    const Vec3& from = moves[i - 1].to;
    moves[i].rapid = moves[i].draw ? rapid_draws_straight(arm, from, moves[i].to, share.bow_mm) &&
                                         rapid_draw_within_accel(arm, fw, from, moves[i].to)
                                   : rapid_is_safe(arm, profile, from, moves[i].to);
  }
  // The one setting a drawing saves, before its first move, and only where the board does not hold it
  // already and some G0 needs it: the EEPROM is not written again for the rest of the drawing.
  const bool any_rapid = std::any_of(moves.begin(), moves.end(), [](const FirmwareMove& m) { return m.rapid; });
  auto render = [&](const std::vector<FirmwareMove>& ms) {
    GcodeLineWriter w(true, g.max_line_chars);
    w.comment("AiSketch drawing for " + profile.name + "; " + std::to_string(ms.size()) + " moves, " +
              compact_number(trajectory.duration(), 2) + " s planned");
    w.comment("F is firmware 4.x joint speed: units of " + compact_number(fw.joint_unit_deg, 2) +
              " deg per minute, at most " + compact_number(fw.max_feed, 0));
    w.command("M2400 S" + std::to_string(fw.work_mode));
    if (any_rapid && fw.saves_g0_accel) w.command("M204 A" + compact_number(fw.g0_accel, 2));
    for (const FirmwareMove& m : ms) {
      w.command(std::string(m.rapid ? "G0 " : "G1 ") + xyz(m.to) + " F" +
                compact_number(std::clamp(m.feed, 0.01, fw.max_feed), 2));
    }
    return w.str();
  };
  tune_feeds(moves, profile, render);
  return render(moves);
}

std::string trajectory_to_uarm3_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  const GcodeSettings& g = profile.gcode;
  GcodeLineWriter w(true, g.max_line_chars);
  w.comment("AiSketch drawing for " + profile.name + " (firmware 3.x protocol); " +
            compact_number(trajectory.duration(), 2) + " s planned");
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
