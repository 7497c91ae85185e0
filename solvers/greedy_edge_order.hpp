// Greedy-edge construction of a drawing order (Bentley's greedy matching, for strokes with two ends):
// the pen-up links between stroke ends are taken shortest first from each end's nearest neighbours,
// never two at one end and never closing a loop, and the fragments left are chained nearest end next
// from home. Local search from this start ends lower than from nearest-neighbour on large drawings
// (benchmarks/results/ordering.md). Distances in the strokes' units; closed strokes are entered at
// their first vertex (the local search re-anchors them).
#pragma once

#include <vector>

#include "core/plan.hpp"

namespace aisketch {

// Steps for every non-empty stroke, from and back to home.
std::vector<PlanStep> greedy_edge_steps(const std::vector<Stroke>& strokes, const Vec2& home, int neighbours = 10);

}  // namespace aisketch
