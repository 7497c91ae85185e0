// Small helpers the benchmark reports share: medians, fixed-point numbers and target lines for Markdown
// tables, and what the held-out split means to a benchmark.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "apps/corpus/held_out_split.hpp"
#include "core/stats.hpp"

namespace aisketch {

inline std::string fmt(double v, int digits = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

// Held out means one thing in every benchmark: the committed split's (data/splits/aisketcher.json,
// apps/corpus/held_out_split.hpp), which training drops and the synthesis reports on. Settings chosen
// before that split was the only one were tuned when every fourth input in corpus order was held out;
// how many of the split's held-out inputs those settings saw, so that a report can say its held-out
// rows are not unseen until the settings are chosen again on the validation photos.
struct EarlierTuning {
  int held_out = 0;     // inputs the split holds out
  int seen_before = 0;  // of them, inputs the settings were tuned on (index % 4 != 3 in corpus order)
};
inline EarlierTuning earlier_tuning(const std::vector<std::filesystem::path>& inputs, const HeldOutSplit& split) {
  EarlierTuning t;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!split.held_out(inputs[i])) continue;
    ++t.held_out;
    if (i % 4 != 3) ++t.seen_before;
  }
  return t;
}
inline std::string earlier_tuning_note(const EarlierTuning& t, const std::string& settings) {
  std::ostringstream s;
  s << t.seen_before << " of the " << t.held_out << " held-out inputs were among those " << settings
    << " were tuned on (then every fourth input in corpus order was held out): not unseen until those are chosen again "
       "on the validation photos";
  return s.str();
}

// "- what: value (target ≥ t) — met", or "— missed by d".
inline std::string target_line(const std::string& what, double value, double target, bool at_least, int digits) {
  const bool met = at_least ? value >= target : value <= target;
  std::ostringstream s;
  s << "- " << what << ": " << fmt(value, digits) << " (target " << (at_least ? "≥ " : "≤ ") << fmt(target, digits)
    << ") — " << (met ? "met" : "missed by " + fmt(std::abs(value - target), digits));
  return s.str();
}

}  // namespace aisketch
