// trajectory.json: the samples of a timed trajectory as compact rows, for offline use and replay,
// streamed to any std::ostream (about 100 bytes a sample). `full` writes every sample, `waypoints` only
// the samples the G-code moves to (a tenth to a hundredth of them), `none` no file at all.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/trajectory.hpp"

namespace aisketch {

enum class TrajectoryDetail { full, waypoints, none };
constexpr TrajectoryDetail kDefaultTrajectoryDetail = TrajectoryDetail::full;
TrajectoryDetail parse_trajectory_detail(const std::string& name);  // throws std::invalid_argument naming the choices
const char* to_string(TrajectoryDetail detail);
const std::vector<std::string>& trajectory_detail_names();  // in enum order

void write_trajectory_json(std::ostream& out, const Trajectory& trajectory, const std::string& robot_name,
                           TrajectoryDetail detail = TrajectoryDetail::full);
std::string trajectory_to_json(const Trajectory& trajectory, const std::string& robot_name,
                               TrajectoryDetail detail = TrajectoryDetail::full);

const char* to_string(MotionPhase phase);

}  // namespace aisketch
