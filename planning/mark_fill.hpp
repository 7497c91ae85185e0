// Fills black marks the way a pen can: inward offset loops of each mark's outline (CGAL straight
// skeleton offsets, one brush pitch apart, the first half a brush in), joined outside-in into one
// continuous path wherever the join stays inside the mark, so a mark usually costs one lift.
#pragma once

#include <vector>

#include "core/sketch_raster.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct MarkFillOptions {
  double pen_width_mm = 1.2;
  double pitch_brushes = 0.8;  // loop spacing in brush widths (< 1 leaves no paper between loops)
  double simplify_px = 0.5;    // outline simplification before offsetting
  int entry_reach_px = 3;      // an entry this close to a mark belongs to it
};

struct MarkFillStats {
  int marks = 0, paths = 0, loops = 0;
  int raster_fallbacks = 0;  // marks whose outline CGAL could not offset (degenerate): offset on the raster instead
};

// marks: a sketch-sized CV_8UC1 mask (255 = mark). Strokes are StrokeKind::Fill paths in paper mm.
// entries_mm: where lines run into marks (paper mm); a mark an entry touches starts its first path
// at the outline point nearest to it, so that the line can go on into the fill without a lift;
// entry_of_path (one per returned stroke) tells which entry a path starts at, or -1.
std::vector<Stroke> fill_marks(const cv::Mat& marks, const SketchRaster& frame, const MarkFillOptions& options,
                               MarkFillStats* stats = nullptr, const std::vector<Vec2>& entries_mm = {},
                               std::vector<int>* entry_of_path = nullptr);

}  // namespace aisketch
