// An independent check of a finished trajectory before G-code is written: positions at 1 kHz
// (linear between samples: IK, joint limits, pen-down points on the paper, pen-up sideways motion
// only once the pen is clear, and, when the workcell has obstacles, FCL collisions of the links and
// pen), and joint speed and acceleration from the samples themselves.
#pragma once

#include <string>
#include <vector>

#include "core/progress.hpp"
#include <nlohmann/json.hpp>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct SafetyViolation {
  double t = 0;
  std::string
      what;  // "joint limit", "joint speed", "joint acceleration", "off paper", "pen-up clearance", "collision: …"
  int joint = -1;  // 0 base, 1 lower arm, 2 upper arm; −1 when not a joint
  double value = 0, limit = 0;
  std::string describe() const;
};

struct SafetyReport {
  std::size_t points_checked = 0, violations = 0;
  std::vector<SafetyViolation> first;  // the earliest few
  bool ok() const { return violations == 0; }
};

struct SafetyOptions {
  double rate_hz = 1000;
  double tolerance = 1e-6;  // relative slack on every limit (rounding only)
  std::size_t keep = 10;
  StageProgress progress;  // samples checked out of the trajectory's
  // Positions only within this of the paper (mm) count as on it, and sideways motion below the
  // clearance only past it (mm): 0 for planned trajectories; whole steps for the arm's motion.
  double position_tolerance_mm = 1e-6;
  bool joint_rates = true;  // joint speed and acceleration from the samples themselves
};

SafetyReport check_trajectory_safety(const Trajectory& trajectory, const RobotProfile& profile,
                                     const SafetyOptions& options = {});

// For the arm's motion (robot/firmware/arm_motion.hpp): positions only (the firmware keeps its own
// per-joint rates, and its blocks meet at corners a sampled derivative cannot resolve), within a
// step's reach of the paper.
SafetyOptions arm_motion_safety_options();

// report.json's form: ok, points_checked, violations and the first violation.
nlohmann::json safety_report_json(const SafetyReport& report);

}  // namespace aisketch
