#include "robot/trajectory_json.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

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

std::string trajectory_to_json(const Trajectory& trajectory, const std::string& robot_name) {
  std::ostringstream os;
  const PhaseTimes times = trajectory.phase_times();
  os << "{\n  \"format\": \"aisketch-trajectory\",\n  \"version\": 1,\n";
  os << "  \"robot\": " << nlohmann::json(robot_name).dump() << ",\n";
  os << "  \"duration_s\": " << trajectory.duration() << ",\n";
  os << "  \"phase_seconds\": {\"draw\": " << times.draw << ", \"travel\": " << times.travel << ", \"lift\": " << times.lift << "},\n";
  os << "  \"columns\": [\"t_s\", \"base_deg\", \"lower_deg\", \"upper_deg\", \"x_mm\", \"y_mm\", \"z_mm\", \"pen_down\", \"phase\", \"waypoint\"],\n";
  os << "  \"samples\": [\n";
  char buf[256];
  auto num = [](double v) { return std::isfinite(v) ? v : 0.0; };
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    const TrajectorySample& s = trajectory.samples[i];
    std::snprintf(buf, sizeof buf, "    [%.4f, %.4f, %.4f, %.4f, %.3f, %.3f, %.3f, %d, \"%s\", %d]%s\n", s.t, num(s.joints_deg[0]),
                  num(s.joints_deg[1]), num(s.joints_deg[2]), s.tool_mm.x(), s.tool_mm.y(), s.tool_mm.z(), s.pen_down ? 1 : 0,
                  to_string(s.phase), s.waypoint ? 1 : 0, i + 1 < trajectory.samples.size() ? "," : "");
    os << buf;
  }
  os << "  ]\n}\n";
  return os.str();
}

}  // namespace aisketch
