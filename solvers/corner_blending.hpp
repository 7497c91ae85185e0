// Replaces each interior corner of a polyline with a circular arc tangent to both segments, then
// samples the smooth path by arc length, so the arm can keep moving through corners instead of
// stopping at every vertex. The arc, and the chord between its ends (what a controller that draws
// straight lines between the knots draws, as firmware 4.x does), stay within max_deviation of the
// polyline, and the corner within max_deviation of them: the corner lies tangent·sin(turn/2) from
// the chord's middle, and the arc runs between the two.
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace aisketch {

struct SampledPath {
  std::vector<double> s;   // arc length at each sample, from 0
  std::vector<Vec2> p;     // position at each sample
  std::vector<char> knot;  // 1 where a line meets an arc (the path's own vertices), and at both ends
  double length() const { return s.empty() ? 0.0 : s.back(); }
};

// max_ds: largest spacing between samples. Points closer than 1e-9 mm are merged first.
SampledPath blend_and_sample(const std::vector<Vec2>& polyline, double max_deviation, double max_ds);

}  // namespace aisketch
