// Numbers as text. parse_number: a setting's value text read as one number, what `--set key=value`
// and the benchmarks' option overrides accept; the whole text must be the number (std::stod's syntax),
// so "0.5x" and "" are refused rather than read as 0.5 and 0. append_fixed: a number written as
// printf's %.*f writes it in the "C" locale, without a stream (the G-code and trajectory writers'
// inner loops).
#pragma once

#include <charconv>
#include <iomanip>
#include <optional>
#include <sstream>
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

inline void append_fixed(std::string& out, double v, int digits) {
  char buf[512];  // the longest finite double in fixed notation is 309 digits before the point
  if (const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits); r.ec == std::errc()) {
    out.append(buf, r.ptr);
    return;
  }
  std::ostringstream os;  // more digits than fit: the stream's way
  os << std::fixed << std::setprecision(digits) << v;
  out += os.str();
}

}  // namespace aisketch
