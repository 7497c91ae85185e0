#include "solvers/timing_mode.hpp"

#include <stdexcept>

#include "core/named_enum.hpp"

namespace aisketch {

const std::vector<std::string>& timing_mode_names() {
  static const std::vector<std::string> names = {"optimal", "trapezoid"};
  return names;
}

std::string to_string(TimingMode mode) { return timing_mode_names().at(std::size_t(mode)); }

TimingMode parse_timing_mode(const std::string& name) {
  return parse_named<TimingMode>(name, timing_mode_names(), "timing");
}

}  // namespace aisketch
