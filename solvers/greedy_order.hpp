// Baseline ordering: from the current pen position, draw the stroke whose nearest end is closest next,
// reversing it when its far end is nearer (vpype `linesort` style); closed strokes start at their nearest vertex.
#pragma once

#include <vector>

#include "core/plan.hpp"

namespace aisketch {

Plan order_greedy(std::vector<Stroke> strokes, const Vec2& home_mm);

// Fills plan.moves from plan.steps: home → first stroke, between strokes, last stroke → home.
void connect_pen_up_moves(Plan& plan);

}  // namespace aisketch
