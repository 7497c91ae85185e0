// The motion the arm makes for a G-code file, as a timed trajectory: the firmware 4.10 model's blocks
// (robot/firmware/firmware_time_estimator.hpp, with the board's CPU, so the arm's own clock with its
// waits) sampled in time along Grbl's ramps, each block joint-linear between whole-step positions,
// as joint angles (degrees) and tool positions (mm, by forward kinematics). Samples fall every
// `period_s` seconds within a block and at every block's end; the last sample of each line's blocks is
// a waypoint; a wait of the arm (CPU, host) is a sample where it stands. The last sample is the arm's
// end: FirmwareEstimate::total_s. This is what trajectory.json holds for a firmware 4.x profile.
#pragma once

#include <string>

#include "core/trajectory.hpp"
#include "kinematics/robot_profile.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"

namespace aisketch {

struct ArmMotion {
  Trajectory trajectory;
  FirmwareEstimate estimate;  // the run it was sampled from (blocks_run kept)
};

// A sample is pen down where the tool is within FirmwareSetup::kOnPaperMm of the paper's plane (whole
// steps put the tip up to a few hundredths of a millimetre off the commanded height).

// Throws std::invalid_argument for a profile without a firmware model (not uarm_swift_pro_4).
ArmMotion arm_motion(const std::string& gcode, const RobotProfile& profile, double period_s = 0.02);

// The sampling alone, for an estimate run with record_blocks (model: the one it ran with).
Trajectory sample_arm_motion(const FirmwareEstimate& estimate, const RobotProfile& profile, const FirmwareModel& model,
                             double period_s = 0.02);

}  // namespace aisketch
