// Renders strokes at brush width onto a raster of the paper: previews and fidelity measures use it.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/plan.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct RenderFrame {
  cv::Size size;  // pixels
  double px_per_mm = 1.0;
  Vec2 origin_mm{0.0, 0.0};  // paper position of the raster's top-left corner
};

// Ink mask (CV_8UC1, 255 = ink) of the strokes drawn with a round brush of width_mm.
cv::Mat render_ink(const std::vector<Stroke>& strokes, const RenderFrame& frame, double width_mm);

// A colour preview of a plan: pen-down strokes in black at brush width, pen-up moves as faint lines.
cv::Mat render_plan_preview(const Plan& plan, double paper_width_mm, double paper_height_mm, double width_mm,
                            double px_per_mm);

}  // namespace aisketch
