// An ordered drawing: which stroke comes when, in which direction, and the pen-up moves between them.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct PlanStep {
  std::size_t stroke = 0;        // index into Plan::strokes
  bool reversed = false;         // draw from the last point to the first
  std::size_t start_vertex = 0;  // closed strokes may start anywhere on the loop
};

// A pen-up move in paper millimetres. When the direct move is blocked, via holds the detour's
// waypoints as (u, v, height above the paper); the pen rises to its lift height first.
struct PenUpMove {
  Vec2 from{0.0, 0.0};
  Vec2 to{0.0, 0.0};
  std::vector<Vec3> via;
};

struct Plan {
  std::vector<Stroke> strokes;
  std::vector<PlanStep> steps;   // drawing order; each stroke appears once
  std::vector<PenUpMove> moves;  // steps.size() + 1 moves: home → first, between strokes, last → home
  Vec2 home_mm{0.0, 0.0};        // where the pen starts and ends, in the paper frame

  // The points of a step in drawing order (closed strokes end back at their start vertex).
  std::vector<Vec2> drawn_points(const PlanStep& step) const {
    const Stroke& s = strokes.at(step.stroke);
    std::vector<Vec2> out;
    const std::size_t n = s.points.size();
    if (n == 0) return out;
    out.reserve(n + 1);
    if (s.closed) {
      for (std::size_t k = 0; k <= n; ++k) {
        const std::size_t i = (step.start_vertex + (step.reversed ? n - k % n : k)) % n;
        out.push_back(s.points[i]);
      }
    } else if (step.reversed) {
      out.assign(s.points.rbegin(), s.points.rend());
    } else {
      out = s.points;
    }
    return out;
  }
};

}  // namespace aisketch
