// A setting's value text read as one number: what `--set key=value` and the benchmarks' option
// overrides accept. The whole text must be the number (std::stod's syntax), so "0.5x" and "" are
// refused rather than read as 0.5 and 0.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace aisketch {

inline std::optional<double> parse_number(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace aisketch
