// A drawing order under a move cost: the strokes as steps, the pen's entry and exit point of each
// step, and the total pen-up cost from home, through every stroke, back to home.
#pragma once

#include <vector>

#include "core/plan.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

class Tour {
 public:
  Tour(const std::vector<Stroke>& strokes, Vec2 home, std::vector<PlanStep> steps);

  std::size_t size() const { return steps_.size(); }
  const std::vector<PlanStep>& steps() const { return steps_; }
  const std::vector<Stroke>& strokes() const { return *strokes_; }
  const Vec2& home() const { return home_; }

  // Entry and exit of the step at position k; positions −1 and size() are home.
  Vec2 entry(long k) const;
  Vec2 exit(long k) const;
  // Cost of the move leaving position k (k = −1 … size() − 1).
  double edge(long k, const MoveCost& c) const { return c(exit(k), entry(k + 1)); }
  double total(const MoveCost& c) const;
  double total_distance() const;

  std::vector<PlanStep>& mutable_steps() { return steps_; }

 private:
  const std::vector<Stroke>* strokes_;
  Vec2 home_;
  std::vector<PlanStep> steps_;
};

// Checks that steps name every stroke exactly once with valid start vertices; throws otherwise.
void check_permutation(const std::vector<PlanStep>& steps, const std::vector<Stroke>& strokes);

}  // namespace aisketch
