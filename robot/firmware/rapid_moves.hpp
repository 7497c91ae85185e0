// Which moves firmware 4.10 may run as G0. A G0 is one joint-space block (4.69 ms of the board's
// CPU, against at least ten pieces for a G1: a drawing of short G1 lines runs at the CPU's pace),
// at the one acceleration the drawing's `M204 A` saved (the profile's firmware_settings.g0_accel),
// but the tool does not follow the straight line: it bows wherever the joints' straight line does.
// - A pen-up move may be a G0 where that bent path is as safe as the straight one: it never goes
//   below the paper, and it moves sideways (more than kRapidSmearMm from where it leaves or meets
//   the paper) only at clearance height or above.
// - A pen-down move may be a G0 where the bent path stays within a bow (the writer's share of the
//   path tolerance, core/path_tolerance.hpp) of the straight line (short lines: the bow grows with the
//   square of the length), and where, at the G0 acceleration, no joint accelerates harder than the
//   profile allows pen-down motion (pen_down_base_accel, pen_down_arm_accel: by default the most a G1
//   ever drives each joint). Grbl gives a block the acceleration of its most-moving axis's cap, so a
//   joint's share of the move sets its acceleration.
// Millimetres, robot frame (the paper's height from the profile's paper plane); accelerations in
// firmware units (80°) per s².
#pragma once

#include <array>
#include <optional>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware/firmware_setup.hpp"

namespace aisketch {

constexpr double kRapidSmearMm = 0.05;     // sideways drift allowed below clearance height
constexpr double kRapidPaperTolMm = 0.01;  // how far below the paper the bent path may reach

// The tool position at fraction s (0..1) along the joints' straight line from a to b, as a G0 moves;
// nullopt when either end is out of reach.
std::optional<Vec3> rapid_point(const UarmKinematics& arm, const Vec3& a, const Vec3& b, double s);

// Whether a G0 from a to b keeps the rules above, checked at samples no more than 0.25 mm of the
// straight line apart (and at least 16), 32 times closer near clearance height. False where the profile has obstacles (pen-up routing plans
// those moves as straight lines) or an end is out of reach.
bool rapid_is_safe(const UarmKinematics& arm, const RobotProfile& profile, const Vec3& a, const Vec3& b);

// Whether a pen-down G0 from a to b draws their straight line within bow_mm, checked at samples no
// more than 0.5 mm apart (and at least 8). False where an end is out of reach.
bool rapid_draws_straight(const UarmKinematics& arm, const Vec3& a, const Vec3& b, double bow_mm);

// The acceleration (units/s²) each joint (lower arm, upper arm, base) gets from a G0 from a to b at
// G0 acceleration g0_accel; nullopt where an end is out of reach.
std::optional<std::array<double, 3>> rapid_joint_accels(const UarmKinematics& arm, const Vec3& a, const Vec3& b,
                                                        double g0_accel);

// Whether a pen-down G0 from a to b keeps every joint within the drawing's pen-down caps at its
// G0 acceleration (FirmwareSetup's pen_down_*_accel and g0_accel).
bool rapid_draw_within_accel(const UarmKinematics& arm, const FirmwareSetup& setup, const Vec3& a, const Vec3& b);

}  // namespace aisketch
