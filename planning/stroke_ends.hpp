// Trims a polyline's ends back along itself: a line's free tips are pulled in so that the pen's round
// end cap stops where the sketch's tapered line ends instead of a pen radius beyond it.
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace aisketch {

// Cuts front_mm and back_mm of arc length off the two ends (each at most a third of the length).
std::vector<Vec2> trim_polyline(const std::vector<Vec2>& points, double front_mm, double back_mm);

double polyline_length(const std::vector<Vec2>& points);

}  // namespace aisketch
