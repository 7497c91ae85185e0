// How a plan's strokes are timed: "optimal" blends the corners and runs the TOPP-RA parametrization
// (solvers/optimal_timing.hpp); "trapezoid" stops at every vertex (solvers/trapezoid_timing.hpp).
#pragma once

#include <string>
#include <vector>

namespace aisketch {

enum class TimingMode { Optimal, Trapezoid };
inline constexpr TimingMode kDefaultTiming = TimingMode::Optimal;

TimingMode parse_timing_mode(const std::string& name);  // throws std::invalid_argument naming the modes
std::string to_string(TimingMode mode);
const std::vector<std::string>& timing_mode_names();  // in enum order

}  // namespace aisketch
