// The optimal order of a small instance by dynamic programming over subsets (Held–Karp), with every
// orientation of open strokes and every start vertex of closed ones. Exponential: up to 14 strokes.
#pragma once

#include <vector>

#include "core/plan.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

constexpr std::size_t kExactOrderMaxStrokes = 14;

struct ExactOrder {
  std::vector<PlanStep> steps;
  double cost = 0.0;
};

// Throws std::invalid_argument for more than kExactOrderMaxStrokes non-empty strokes.
ExactOrder exact_order(const std::vector<Stroke>& strokes, const Vec2& home, const MoveCost& cost);

}  // namespace aisketch
