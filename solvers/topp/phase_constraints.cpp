#include "solvers/topp/phase_constraints.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

PhaseConstraints joint_phase_constraints(const JointPath& path, const JointMotionLimits& lim, bool interpolate) {
  PhaseConstraints c;
  const std::size_t n = path.s.size();
  c.s = path.s;
  c.x_max.assign(n, lim.path_speed_mm_s * lim.path_speed_mm_s);
  c.rows.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double d = std::abs(path.dq[i][j]);
      if (d > 1e-12) c.x_max[i] = std::min(c.x_max[i], (lim.speed_deg_s / d) * (lim.speed_deg_s / d));
      c.rows[i].push_back({path.dq[i][j], path.ddq[i][j], -lim.accel_deg_s2, lim.accel_deg_s2});
    }
  }
  if (interpolate)
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double ds = c.s[i + 1] - c.s[i];
      for (int j = 0; j < 3; ++j)
        c.rows[i].push_back(
            {path.dq[i + 1][j] + 2 * ds * path.ddq[i + 1][j], path.ddq[i + 1][j], -lim.accel_deg_s2, lim.accel_deg_s2});
    }
  return c;
}

}  // namespace aisketch
