// The same time-optimal path parameterization posed as the convex NLP of Verscheure et al. (2009),
// b = ṡ² at the grid points and a = s̈ on the intervals, minimizing Σ 2Δs/(√bᵢ + √bᵢ₊₁), and solved
// with Ipopt: the reference the fast reachability pass is checked against.
#pragma once

#include "solvers/topp/phase_constraints.hpp"
#include "solvers/topp/reachability_solver.hpp"

namespace aisketch {

// Throws std::runtime_error when Ipopt does not converge.
PhaseProfile solve_topp_with_ipopt(const PhaseConstraints& constraints, double tolerance = 1e-8);

}  // namespace aisketch
