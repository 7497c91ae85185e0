// Lower bounds on the pen-up cost of any order (every direction of open strokes, every start vertex of
// closed ones), so every plan can report its gap; the larger of the two below is returned.
// - Always: the plain 1-tree over a node per stroke plus home, weighted by the move cost's
//   distance-only lower bound at the closest pair of candidate ends; its minimum spanning tree comes
//   from the Delaunay triangulation of every candidate end (CGAL), exact because the weights grow
//   with distance.
// - Up to dense_limit ends also: the Held–Karp 1-tree bound over the pen's entries and exits, a node
//   per open stroke's end (the stroke between its two ends is an edge every tour holds) and one per
//   closed stroke, weighted by the move cost itself (between each node and its exact_neighbours
//   nearest; all pairs up to exact_all_up_to ends) and the distance-only bound beyond, tightened by
//   subgradient ascent on node penalties (dense Prim over the strokes).
#pragma once

#include <string>
#include <vector>

#include "core/stroke.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

struct BoundOptions {
  std::size_t dense_limit = 2000;     // ends (open strokes count two, closed one)
  std::size_t exact_all_up_to = 800;  // ends: the move cost between every pair
  std::size_t exact_neighbours = 16;  // beyond: the move cost to each end's nearest, the bound further
  double time_limit_ms = 200.0;
  int max_iterations = 300;
  double upper_bound = -1.0;  // a known tour cost steers the subgradient step; < 0 if unknown
};

struct OrderBound {
  double value = 0.0;
  std::string method;  // "held-karp-ends", "1tree-delaunay", "exact" (one stroke), "trivial" (none)
  int iterations = 0;
};

OrderBound order_lower_bound(const std::vector<Stroke>& strokes, const Vec2& home, const MoveCost& cost,
                             const BoundOptions& options = {});

}  // namespace aisketch
