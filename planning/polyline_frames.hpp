// Arc-length views of a polyline that the stroke clean-up steps share: the direction a line leaves
// through one of its ends, and even resampling with a tangent per sample. Paper millimetres.
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace aisketch {

// Unit direction in which the polyline leaves through its last point (at_back) or its first, measured
// over the last `over_mm` of arc length (the whole line when shorter); zero for a line of no length.
Vec2 end_direction(const std::vector<Vec2>& points, bool at_back, double over_mm);

struct PolylineSample {
  Vec2 p;        // on the polyline
  Vec2 tangent;  // unit, along the polyline's direction
  double s;      // arc length from the first point, mm
};

// Samples `step_mm` apart along the polyline (closed: around it), the first at its first point and
// the last at its end; a polyline of no length gives one sample with a zero tangent.
std::vector<PolylineSample> resample_polyline(const std::vector<Vec2>& points, bool closed, double step_mm);

// Douglas–Peucker within tolerance_mm of the segments (an open polyline's ends kept; a closed one that would fall
// below three points is returned as it is).
// With chord_ratio > 0, a chord may also stray by at most that share of its own length.
std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& points, bool closed, double tolerance_mm,
                                    double chord_ratio = 0.0);

}  // namespace aisketch
