// Small helpers the benchmark reports share: medians, fixed-point numbers and target lines for Markdown
// tables, and the fixed held-out split of the corpora.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "core/stats.hpp"

namespace aisketch {

inline std::string fmt(double v, int digits = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

// The held-out split of a corpus in its corpus order: every fourth input (index % 4 == 3), never
// used to tune what a benchmark reports on it.
inline bool held_out(std::size_t index) { return index % 4 == 3; }

// "- what: value (target ≥ t) — met", or "— missed by d".
inline std::string target_line(const std::string& what, double value, double target, bool at_least, int digits) {
  const bool met = at_least ? value >= target : value <= target;
  std::ostringstream s;
  s << "- " << what << ": " << fmt(value, digits) << " (target " << (at_least ? "≥ " : "≤ ") << fmt(target, digits)
    << ") — " << (met ? "met" : "missed by " + fmt(std::abs(value - target), digits));
  return s.str();
}

}  // namespace aisketch
