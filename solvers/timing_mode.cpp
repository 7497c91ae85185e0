#include "solvers/timing_mode.hpp"

#include <stdexcept>

namespace aisketch {

const std::vector<std::string>& timing_mode_names() {
  static const std::vector<std::string> names = {"optimal", "trapezoid"};
  return names;
}

std::string to_string(TimingMode mode) { return timing_mode_names().at(std::size_t(mode)); }

TimingMode parse_timing_mode(const std::string& name) {
  const auto& names = timing_mode_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return TimingMode(i);
  throw std::invalid_argument("timing must be 'optimal' or 'trapezoid', not '" + name + "'");
}

}  // namespace aisketch
