// trajectory.json: every sample of a timed trajectory as compact rows, for offline use and replay.
#pragma once

#include <string>

#include "core/trajectory.hpp"

namespace aisketch {

std::string trajectory_to_json(const Trajectory& trajectory, const std::string& robot_name);

const char* to_string(MotionPhase phase);

}  // namespace aisketch
