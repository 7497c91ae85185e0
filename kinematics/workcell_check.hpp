// Checks a profile's workcell before anything is planned on it: every point of the paper reachable at
// pen-down and pen-up height, home reachable, and no obstacle covering the paper (one at its edge, a
// clamp, is allowed: strokes under it fail the safety check and pen-up moves route around it).
#pragma once

#include "kinematics/robot_profile.hpp"

namespace aisketch {

// Throws ConfigError naming the first problem: a paper corner ("paper corner top-left (x 290, y 80,
// z 0) is out of reach: elbow angle limit"), then any edge or inner point (5 mm grid), home, or the
// obstacle that covers the paper (its centre or more than a quarter of it).
void validate_workcell(const RobotProfile& profile);

}  // namespace aisketch
