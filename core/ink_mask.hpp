// The project's one ink convention, and its one binarizer and speck remover.
// An ink mask is CV_8UC1 with 255 where there is ink and 0 on the paper: SketchRaster::ink, what the
// planner reads. A sketch picture is the same drawing as people see it, dark ink on white paper (a
// synthesizer's output, a PNG on disk); the binary picture of a mask is sketch_picture(mask).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

// 255 where gray < threshold · 255 (the paper binarizes at 0.5), 0 elsewhere; any depth, one channel.
cv::Mat ink_mask(const cv::Mat& gray, double threshold);

// A mask as a binary picture: 0 (black ink) where the mask is set, 255 (paper) elsewhere.
cv::Mat sketch_picture(const cv::Mat& ink_mask);

// A picture binarized: sketch_picture(ink_mask(gray, threshold)), black ink on white, CV_8UC1 0/255.
cv::Mat binary_picture(const cv::Mat& gray, double threshold);

// Sets to 0 every pixel of `mask` whose label (CV_32S, as cv::connectedComponents gives) is marked
// in `drop`; `drop` has one entry per label.
void clear_labelled(cv::Mat& mask, const cv::Mat& labels, const std::vector<uchar>& drop);

// Drops the mask's 8-connected ink components of fewer than min_area_px pixels (dust that only costs
// pen lifts) and returns how many it dropped; min_area_px ≤ 1 drops nothing.
int remove_ink_specks(cv::Mat& ink_mask, int min_area_px);

}  // namespace aisketch
