#include "robot/gcode/feedrate.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

double feedrate_for_joint_speed(double deg_per_s, const GcodeSettings& settings) {
  const double f = deg_per_s * 60.0 / settings.joint_unit_deg;
  return std::clamp(std::ceil(f * 100.0) / 100.0, 0.01, settings.max_feedrate);
}

double joint_speed_for_feedrate(double feedrate, const GcodeSettings& settings) {
  return std::min(feedrate, settings.max_feedrate) * settings.joint_unit_deg / 60.0;
}

}  // namespace aisketch
