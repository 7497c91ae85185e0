// Path constraints in the phase plane (x = ṡ², u = s̈), kept apart from the solver as in TOPP-RA:
// each grid point gets rows lo ≤ a·u + b·x ≤ hi and an upper bound on x.
#pragma once

#include <vector>

#include "solvers/topp/joint_path.hpp"

namespace aisketch {

struct PhaseRow {
  double a = 0, b = 0, lo = 0, hi = 0;
};

struct PhaseConstraints {
  std::vector<double> s;                    // grid
  std::vector<double> x_max;                // ṡ² caps (speed cap, joint speeds)
  std::vector<std::vector<PhaseRow>> rows;  // per grid point
};

struct JointMotionLimits {
  double speed_deg_s = 133.0, accel_deg_s2 = 400.0;  // every joint alike, as the firmware drives them
  double path_speed_mm_s = 50.0;                     // the drawing-speed cap
};

// |q'ⱼ|·ṡ ≤ speed, |q'ⱼ·s̈ + q''ⱼ·ṡ²| ≤ accel, ṡ ≤ path speed. With `interpolate` (TOPP-RA's
// first-order interpolation scheme) the acceleration rows of grid point i+1 are also imposed on
// interval i through x_{i+1} = x_i + 2Δs·u_i, which keeps the limits between grid points as well.
PhaseConstraints joint_phase_constraints(const JointPath& path, const JointMotionLimits& limits,
                                         bool interpolate = true);

}  // namespace aisketch
