// How faithfully strokes redraw a sketch: render them at brush width at the sketch's resolution and
// compare with its ink, each within a pixel tolerance of the other (recall, precision, F-score), plus
// an overlay for the eye (drawn ink black, missed ink red, extra ink blue).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/sketch_raster.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct Fidelity {
  double recall = 0, precision = 0, f_score = 0;
  cv::Mat overlay;  // CV_8UC3 at the sketch's size
};

Fidelity measure_fidelity(const SketchRaster& sketch, const std::vector<Stroke>& strokes, double pen_width_mm,
                          int tolerance_px = 1);

}  // namespace aisketch
