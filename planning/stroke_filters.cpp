#include "planning/stroke_filters.hpp"

#include <algorithm>

namespace aisketch {

int drop_short_strokes(std::vector<Stroke>& strokes, double min_mm) {
  if (min_mm <= 0) return 0;
  const auto before = strokes.size();
  strokes.erase(std::remove_if(strokes.begin(), strokes.end(),
                               [&](const Stroke& s) {
                                 double len = s.length();
                                 if (s.closed && s.points.size() > 1)
                                   len += (s.points.front() - s.points.back()).norm();
                                 return len < min_mm;
                               }),
                strokes.end());
  return int(before - strokes.size());
}

}  // namespace aisketch
