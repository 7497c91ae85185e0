// The one place where firmware 4.x speed units are converted. Its G1 F is not mm/min: it is a
// joint-space speed in units per minute where one unit is joint_unit_deg (80°), clamped to max_feedrate
// (100, i.e. 100 · 80° / 60 s ≈ 133°/s).
#pragma once

#include "kinematics/robot_profile.hpp"

namespace aisketch {

double feedrate_for_joint_speed(double deg_per_s, const GcodeSettings& settings);
double joint_speed_for_feedrate(double feedrate, const GcodeSettings& settings);

}  // namespace aisketch
