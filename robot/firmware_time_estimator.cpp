#include "robot/firmware_time_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinematics/uarm_kinematics.hpp"
#include "robot/gcode_parser.hpp"

namespace aisketch {

namespace {

struct Block {
  Eigen::Vector3d unit;  // direction in joint units
  double length = 0, v_max = 0, accel = 0;
  double entry = 0, entry_max = 0;
  std::size_t line = 0;  // index into the motion lines
};

Eigen::Vector3d joint_units(const UarmKinematics& arm, const Vec3& p, double unit_deg, int line_no) {
  JointAngles q;
  const LimitViolation v = arm.solve(p, q);
  if (v != LimitViolation::None) throw std::invalid_argument("G-code line " + std::to_string(line_no) + ": target out of the arm's limits (" + to_string(v) + ")");
  return Eigen::Vector3d(q.base, q.lower, q.upper) / unit_deg;
}

}  // namespace

BlockLimits firmware_block_limits(double f) { return {f / 60.0, 0.5 + f * 4.5 / 100.0}; }

double block_time(double length, double v0, double v1, double vmax, double a) {
  if (length <= 0) return 0.0;
  const double vp = std::min(vmax, std::sqrt(std::max(0.0, (2 * a * length + v0 * v0 + v1 * v1) / 2)));
  if (vp <= 0) return 0.0;
  const double d_up = std::max(0.0, (vp * vp - v0 * v0) / (2 * a)), d_down = std::max(0.0, (vp * vp - v1 * v1) / (2 * a));
  const double cruise = std::max(0.0, length - d_up - d_down);
  return std::max(0.0, vp - v0) / a + std::max(0.0, vp - v1) / a + cruise / vp;
}

FirmwareEstimate estimate_firmware_time(const std::string& gcode, const RobotProfile& profile, const FirmwareModel& model) {
  if (profile.gcode.dialect != "uarm_swift_pro_4") throw std::invalid_argument("the firmware time model covers uarm_swift_pro_4 only, not " + profile.gcode.dialect);
  const UarmKinematics arm(profile);
  const double unit = profile.gcode.joint_unit_deg;
  const std::vector<ToolpathPoint> path = gcode_toolpath(gcode, profile);
  FirmwareEstimate est;
  std::vector<Block> blocks;
  Vec3 at = profile.home_mm;
  Eigen::Vector3d q_at = joint_units(arm, at, unit, 0);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const ToolpathPoint& p = path[k];
    est.line_no.push_back(p.line_no);
    est.line_s.push_back(0.0);
    const double f = std::clamp(p.feed > 0 ? p.feed : profile.gcode.max_feedrate, 1e-3, profile.gcode.max_feedrate);
    const BlockLimits lim = firmware_block_limits(f);
    const double v = lim.speed, a = lim.accel;
    const double length_mm = (p.tool_mm - at).norm();
    const int pieces = p.rapid ? 1 : std::max(model.min_pieces, int(std::ceil(length_mm * model.pieces_per_length_over_f / f)));
    for (int i = 1; i <= pieces; ++i) {
      const Vec3 target = at + (p.tool_mm - at) * (double(i) / pieces);
      const Eigen::Vector3d q = joint_units(arm, target, unit, p.line_no);
      const Eigen::Vector3d d = q - q_at;
      q_at = q;
      if (d.norm() < 1e-9) continue;
      blocks.push_back({d.normalized(), d.norm(), v, a, 0, 0, k});
    }
    at = p.tool_mm;
  }
  // Junction limits, then the backward and forward passes of the planner.
  for (std::size_t i = 1; i < blocks.size(); ++i) {
    const double cos_theta = -blocks[i - 1].unit.dot(blocks[i].unit);
    double vj = std::min(blocks[i - 1].v_max, blocks[i].v_max);
    if (cos_theta > -0.999999) {
      const double sin_half = std::sqrt(std::max(0.0, 0.5 * (1 - cos_theta)));
      const double a = std::min(blocks[i - 1].accel, blocks[i].accel);
      vj = std::min(vj, std::sqrt(a * model.junction_deviation_units * sin_half / std::max(1e-12, 1 - sin_half)));
    }
    blocks[i].entry_max = vj;
  }
  for (std::size_t i = blocks.size(); i-- > 0;) {
    const double exit = i + 1 < blocks.size() ? blocks[i + 1].entry_max : 0.0;
    blocks[i].entry_max = std::min(blocks[i].entry_max, std::sqrt(exit * exit + 2 * blocks[i].accel * blocks[i].length));
  }
  double v = 0.0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    Block& b = blocks[i];
    b.entry = std::min(b.entry_max, v);
    if (i == 0) b.entry = 0.0;
    const double exit_cap = i + 1 < blocks.size() ? blocks[i + 1].entry_max : 0.0;
    const double exit = std::min(exit_cap, std::sqrt(b.entry * b.entry + 2 * b.accel * b.length));
    const double t = block_time(b.length, b.entry, exit, b.v_max, b.accel);
    est.line_s[b.line] += t;
    est.total_s += t;
    v = exit;
  }
  est.blocks = int(blocks.size());
  return est;
}

}  // namespace aisketch
