// The thinning stroke extractor: thin the ink to one-pixel centre lines and trace the branches between
// junctions and ends. The paper's way draws each branch as its own stroke; with cover_trails the
// branches form a graph (adjacent junction pixels merged into one node) covered by the fewest trails.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/sketch_raster.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct ThinningTracerOptions {
  int smooth_passes = 2;     // [1 2 1]/4 passes along each chain (ends fixed) to remove pixel staircases
  double simplify_px = 0.5;  // Douglas–Peucker tolerance on the smoothed chains
  bool cover_trails = true;  // false: one stroke per traced branch (the paper's extractor)
  // With cover_trails: free tips (branch ends at no junction) are pulled in by this much, except
  // where keep_tips (sketch-sized mask) is set, e.g. where a line runs into a filled mark.
  double tip_retract_mm = 0.0;
  cv::Mat keep_tips;
};

// Traces a one-pixel skeleton (CV_8UC1, non-zero = on) into pixel chains, columns and rows as x, y.
std::vector<std::vector<cv::Point>> trace_skeleton(const cv::Mat& skeleton, std::vector<bool>* closed = nullptr);

// Thinning (Guo–Hall, which keeps two-pixel diagonals that Zhang–Suen erases), tracing and simplification; strokes are in paper millimetres.
// trail_floor: the fewest strokes that can draw the traced centre lines (see trail_cover.hpp), for
// reports and benchmarks.
std::vector<Stroke> extract_strokes_by_thinning(const SketchRaster& sketch, const ThinningTracerOptions& options = {},
                                                std::size_t* trail_floor = nullptr);

}  // namespace aisketch
