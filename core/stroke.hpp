// One pen-down mark: a polyline on the paper, drawn along its centre line or as a fill path.
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace aisketch {

enum class StrokeKind { Line, Fill };

struct Stroke {
  std::vector<Vec2> points;  // paper millimetres; a closed stroke does not repeat its first point
  bool closed = false;
  StrokeKind kind = StrokeKind::Line;

  double length() const {
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
    if (closed && points.size() > 2) total += (points.front() - points.back()).norm();
    return total;
  }
};

}  // namespace aisketch
