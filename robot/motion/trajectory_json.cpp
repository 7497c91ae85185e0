#include "robot/motion/trajectory_json.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/named_enum.hpp"
#include "core/number_text.hpp"

namespace aisketch {

const char* to_string(MotionPhase phase) {
  switch (phase) {
    case MotionPhase::Draw: return "draw";
    case MotionPhase::Travel: return "travel";
    case MotionPhase::Lift: return "lift";
    case MotionPhase::Drop: return "drop";
  }
  return "?";
}

const std::vector<std::string>& trajectory_detail_names() {
  static const std::vector<std::string> names = {"full", "waypoints", "none"};
  return names;
}

TrajectoryDetail parse_trajectory_detail(const std::string& name) {
  return parse_named<TrajectoryDetail>(name, trajectory_detail_names(), "trajectory");
}

const char* to_string(TrajectoryDetail detail) { return trajectory_detail_names().at(std::size_t(detail)).c_str(); }

void write_trajectory_json(std::ostream& os, const Trajectory& trajectory, const std::string& robot_name,
                           TrajectoryDetail detail) {
  const PhaseTimes times = trajectory.phase_times();
  os << "{\n  \"format\": \"aisketch-trajectory\",\n  \"version\": 1,\n";
  os << "  \"robot\": " << nlohmann::json(robot_name).dump() << ",\n";
  os << "  \"duration_s\": " << trajectory.duration() << ",\n";
  os << "  \"phase_seconds\": {\"draw\": " << times.draw << ", \"travel\": " << times.travel
     << ", \"lift\": " << times.lift << "},\n";
  os << "  \"samples_kept\": \"" << to_string(detail) << "\",\n";
  os << "  \"columns\": [\"t_s\", \"base_deg\", \"lower_deg\", \"upper_deg\", \"x_mm\", \"y_mm\", \"z_mm\", "
        "\"pen_down\", \"phase\", \"waypoint\"],\n";
  os << "  \"samples\": [";
  auto num = [](double v) { return std::isfinite(v) ? v : 0.0; };
  // Each number as printf's %.Nf writes it (a stream or printf per number was most of the file's
  // time: two files of some thousand samples each per draw).
  std::string line;
  auto fixed = [&line](double v, int digits) { append_fixed(line, v, digits); };
  bool first = true;
  for (const TrajectorySample& s : trajectory.samples) {
    if (detail == TrajectoryDetail::waypoints && !s.waypoint) continue;
    line.assign(first ? "\n    [" : ",\n    [");
    fixed(s.t, 4);
    for (int j = 0; j < 3; ++j) line += ", ", fixed(num(s.joints_deg[std::size_t(j)]), 4);
    for (int j = 0; j < 3; ++j) line += ", ", fixed(s.tool_mm[j], 3);
    line += s.pen_down ? ", 1, \"" : ", 0, \"";
    line += to_string(s.phase);
    line += s.waypoint ? "\", 1]" : "\", 0]";
    os << line;
    first = false;
  }
  os << "\n  ]\n}\n";
}

std::string trajectory_to_json(const Trajectory& trajectory, const std::string& robot_name, TrajectoryDetail detail) {
  std::ostringstream os;
  write_trajectory_json(os, trajectory, robot_name, detail);
  return os.str();
}

}  // namespace aisketch
