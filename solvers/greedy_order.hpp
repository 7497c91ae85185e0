// Baseline ordering: from the current pen position, draw the stroke whose nearest end is closest next,
// reversing it when its far end is nearer (vpype `linesort` style); closed strokes start at their
// nearest vertex. A k-d tree over every candidate end makes it O(n log n).
#pragma once

#include <optional>
#include <vector>

#include "core/plan.hpp"

namespace aisketch {

// Steps for every non-empty stroke, starting from `start`; with first_stroke set, that stroke is drawn
// first as given (vpype keeps the first line in place).
std::vector<PlanStep> greedy_steps(const std::vector<Stroke>& strokes, const Vec2& start,
                                   std::optional<std::size_t> first_stroke = std::nullopt);

Plan order_greedy(std::vector<Stroke> strokes, const Vec2& home_mm);

// Fills plan.moves from plan.steps: home → first stroke, between strokes, last stroke → home.
void connect_pen_up_moves(Plan& plan);

}  // namespace aisketch
