// Writes strokes as an SVG of paths in millimetres (one <path> per stroke, in the given order).
#pragma once

#include <string>
#include <vector>

#include "core/plan.hpp"

namespace aisketch {

std::string plan_to_svg(const Plan& plan, double paper_width_mm, double paper_height_mm, double pen_width_mm);

}  // namespace aisketch
