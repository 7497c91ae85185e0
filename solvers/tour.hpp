// A drawing order under a move cost: the strokes as steps, the pen's entry and exit point of each
// step, and the total pen-up cost from home, through every stroke, back to home.
#pragma once

#include <array>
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

  // Entry and exit of the step at position k; positions −1 and size() are home. Inline, from a copy
  // of each open stroke's two ends: the local search asks for them millions of times.
  Vec2 entry(long k) const { return end_of(k, false); }
  Vec2 exit(long k) const { return end_of(k, true); }
  // Cost of the move leaving position k (k = −1 … size() − 1).
  double edge(long k, const MoveCost& c) const { return c(exit(k), entry(k + 1)); }
  double total(const MoveCost& c) const;
  double total_distance() const;

  std::vector<PlanStep>& mutable_steps() { return steps_; }

 private:
  Vec2 end_of(long k, bool exit) const {
    if (k < 0 || k >= long(steps_.size())) return home_;
    const PlanStep& s = steps_[std::size_t(k)];
    if (closed_[s.stroke]) return (*strokes_)[s.stroke].points[s.start_vertex];
    return ends_[s.stroke][s.reversed != exit ? 1 : 0];
  }

  const std::vector<Stroke>* strokes_;
  Vec2 home_;
  std::vector<PlanStep> steps_;
  std::vector<std::array<Vec2, 2>> ends_;  // each stroke's first and last point
  std::vector<char> closed_;
};

// Checks that steps name every stroke exactly once with valid start vertices; throws otherwise.
void check_permutation(const std::vector<PlanStep>& steps, const std::vector<Stroke>& strokes);

}  // namespace aisketch
