// Checks a profile's workcell before anything is planned on it: every point of the paper reachable at
// pen-down and pen-up height, home reachable, and no obstacle on the paper.
#pragma once

#include "kinematics/robot_profile.hpp"

namespace aisketch {

// Throws ConfigError naming the first problem: a paper corner ("paper corner top-left (x 290, y 80,
// z 0) is out of reach: elbow angle limit"), then any edge or inner point (5 mm grid), home, or the
// obstacle that lies on the paper.
void validate_workcell(const RobotProfile& profile);

}  // namespace aisketch
