// Lower bounds on the pen-up cost of any order, so every plan can report its gap; the larger of the
// two below is returned.
// The stroke graph has a node per stroke plus home; the weight between two nodes is the move cost's
// distance-only lower bound at the closest pair of their candidate ends.
// - Always: the plain 1-tree (π = 0), whose minimum spanning tree comes from the Delaunay
//   triangulation of every candidate end (CGAL), exact because the weights grow with distance.
// - Up to dense_limit strokes also: the Held–Karp 1-tree bound with subgradient ascent on node
//   penalties (dense Prim; large loops enter through an enclosing disc, which is weaker).
#pragma once

#include <string>
#include <vector>

#include "core/stroke.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

struct BoundOptions {
  std::size_t dense_limit = 3000;
  double time_limit_ms = 200.0;
  int max_iterations = 300;
  double upper_bound = -1.0;  // a known tour cost steers the subgradient step; < 0 if unknown
};

struct OrderBound {
  double value = 0.0;
  std::string method;  // "held-karp-1tree", "1tree-delaunay", "trivial"
  int iterations = 0;
};

OrderBound order_lower_bound(const std::vector<Stroke>& strokes, const Vec2& home, const MoveCost& cost, const BoundOptions& options = {});

}  // namespace aisketch
