// The TOPP-RA pass: a backward sweep computes at each grid point the largest ṡ² from which the end
// can still be reached at rest, a forward sweep then takes the greatest admissible s̈ at every step.
// Each step is a two-variable linear program, solved exactly here by bisection on x over the
// interval where the u-bounds stay consistent.
#pragma once

#include <vector>

#include "solvers/topp/phase_constraints.hpp"

namespace aisketch {

struct PhaseProfile {
  std::vector<double> x;  // ṡ² at each grid point (0 at both ends)
  std::vector<double> u;  // s̈ on each interval
  std::vector<double> t;  // time at each grid point
  double duration() const { return t.empty() ? 0.0 : t.back(); }
};

PhaseProfile solve_reachability(const PhaseConstraints& constraints);

}  // namespace aisketch
