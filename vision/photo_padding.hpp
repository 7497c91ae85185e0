// Flat padding along a photo's edges: the black (or white) frame or wedge that an earlier crop or
// rotation left there (the AiSketcher corpus has both). Its straight edge against the photo is no
// part of the portrait, yet synthesis draws it as a line. Each side is scanned line by line for the
// run of flat pixels from the edge; where those runs follow one straight line (a frame: constant; a
// wedge: sloped), or two that meet, on most lines, the region up to that line is padding, even where dark clothes or
// hair touching the frame make some runs longer. Padding is filled with the nearest other pixel, as
// if the photo went on. A dark backdrop around a person is not padding: its runs follow the
// person's outline, not a straight line.
#pragma once

#include <opencv2/core.hpp>

namespace aisketch {

struct PaddingOptions {
  int flat_tolerance = 24;     // padding pixels are within this of pure black (or pure white) in every channel
  double min_fit_share = 0.6;  // of a side's scan lines whose run lies within fit_residual_px of the fitted line
  double fit_residual_px = 2.0;
  int edge_ring_px = 2;          // JPEG-blurred pixels beyond the fitted edge that go with the padding
  double min_share = 0.003;      // of the picture, for padding to count
  double max_side_share = 0.25;  // of the picture, at most, on one side: more is a backdrop
  double fill_blur_px = 12;      // Gaussian σ over the filled padding
};

// CV_8UC1, 255 on padding; all zero when the photo has none.
cv::Mat photo_padding(const cv::Mat& bgr, const PaddingOptions& options = {});

// The photo with its padding (if any) replaced by the nearest other pixel's colour, blurred so the
// edge's detail is not repeated as streaks; `filled` (optional) receives the padding's pixel count.
cv::Mat fill_photo_padding(const cv::Mat& bgr, const PaddingOptions& options = {}, int* filled = nullptr);

}  // namespace aisketch
