// Covers a stroke graph (centre-line branches meeting at junctions) with the fewest pen-down trails:
// per connected component max(1, odd-degree nodes / 2), reached by pairing the odd nodes and walking
// an Euler circuit (Hierholzer) that prefers to continue straight through junctions.
#pragma once

#include <vector>

#include "core/geometry.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct StrokeGraph {
  struct Edge {
    int a = 0, b = 0;
    std::vector<Vec2> points;  // from node a to node b, ends included
  };
  std::vector<Vec2> nodes;
  std::vector<Edge> edges;
};

// Σ over components that have edges of max(1, odd-degree nodes / 2).
std::size_t trail_floor(const StrokeGraph& graph);

// One stroke per trail, every edge drawn exactly once; a trail that returns to its start is closed.
std::vector<Stroke> cover_with_trails(const StrokeGraph& graph);

}  // namespace aisketch
