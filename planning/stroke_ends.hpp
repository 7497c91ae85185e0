// Trims a polyline's ends back along itself: a line's free tips are pulled in so that the pen's round
// end cap stops where the sketch's tapered line ends instead of a pen radius beyond it.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/geometry.hpp"
#include "core/sketch_raster.hpp"
#include "planning/trail_cover.hpp"

namespace aisketch {

// Cuts front_mm and back_mm of arc length off the two ends (each at most a third of the length).
std::vector<Vec2> trim_polyline(const std::vector<Vec2>& points, double front_mm, double back_mm);

double polyline_length(const std::vector<Vec2>& points);

// Pulls every free tip (a degree-1 node's branch end) of a stroke graph in by mm; the node moves
// with it. Not where keep_tips (sketch-sized mask, may be empty) is set, e.g. where a line runs into a mark.
void retract_tips(StrokeGraph& graph, const SketchRaster& sketch, double mm, const cv::Mat& keep_tips);

}  // namespace aisketch
