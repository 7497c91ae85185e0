// Writes strokes as an SVG of paths in millimetres (one <path> per stroke, in the given order).
#pragma once

#include <string>
#include <vector>

#include "core/plan.hpp"

namespace aisketch {

std::string plan_to_svg(const Plan& plan, double paper_width_mm, double paper_height_mm, double pen_width_mm);

// The plan's paths in the order drawn, under a root with the given attributes (units kept as they
// were in the source document). Curves are written as the flattened polylines.
std::string plan_to_svg_document(const Plan& plan, const std::string& width, const std::string& height,
                                 const std::string& viewbox, double stroke_width);

}  // namespace aisketch
