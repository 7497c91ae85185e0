// Splits a sketch's ink into thin lines, which the pen draws along their centre line, and black
// marks (eyeballs, dark brows, dark hair), which it fills: a mark is ink that a disc of
// mark_width_brushes pen widths fits into (an opening on the distance transform), so a line never becomes one.
#pragma once

#include <opencv2/core.hpp>

namespace aisketch {

struct InkSplit {
  cv::Mat lines;  // CV_8UC1 255/0
  cv::Mat marks;  // CV_8UC1 255/0; disjoint from lines
  int mark_count = 0;
};

// brush_px: the pen's width in sketch pixels. A candidate mark whose area exceeds max_elongation
// times its largest inscribed disc's is a thick line and stays a line; so do marks under
// min_mark_area_px (at least a brush width squared).
InkSplit split_ink(const cv::Mat& ink, double brush_px, double mark_width_brushes = 2.5, double max_elongation = 8.0,
                   int min_mark_area_px = 0);

}  // namespace aisketch
