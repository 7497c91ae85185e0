// Which moves firmware 4.10 may run as G0. A G0 is one joint-space block (4.69 ms of the board's
// CPU, against at least ten pieces for a G1: a drawing of short G1 lines runs at the CPU's pace),
// at the acceleration `M204 A` sets, but the tool does not follow the straight line: it bows
// wherever the joints' straight line does.
// - A pen-up move may be a G0 where that bent path is as safe as the straight one: it never goes
//   below the paper, and it moves sideways (more than kRapidSmearMm from where it leaves or meets
//   the paper) only at clearance height or above. It runs at kTravelG0Accel, the firmware's default.
// - A pen-down move may be a G0 where the bent path stays within a bow (the writer's share of the
//   path tolerance, core/path_tolerance.hpp) of the straight line (short lines: the bow grows with the square of the length). It runs at
//   kDrawG0Accel on every joint, the most a G1 ever gives the base, so no joint is driven harder
//   than a G1 at F ≥ 18 would drive it.
// Millimetres, robot frame; accelerations in firmware units (80°) per s².
#pragma once

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"

namespace aisketch {

constexpr double kRapidSmearMm = 0.05;   // sideways drift allowed below clearance height
constexpr double kRapidPaperTolMm = 0.01;  // how far below the paper the bent path may reach
constexpr double kTravelG0Accel = 10.0;  // defaults_generic.h's G0 acceleration
constexpr double kDrawG0Accel = 1.3;     // mc_line's cap on the base joint's G1 acceleration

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

}  // namespace aisketch
