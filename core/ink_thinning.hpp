// Guo–Hall thinning of an ink mask to one-pixel centre lines: the same result as
// cv::ximgproc::thinning(mask, out, THINNING_GUOHALL), which the planner's thinning extractor and
// the sketch post-processing used, without loading opencv_ximgproc (it pulls in imgcodecs and with
// it GDAL: a noticeable share of every cold start).
#pragma once

#include <opencv2/core.hpp>

namespace aisketch {

// CV_8UC1 in (ink ≥ 128, as in a 0/255 mask), CV_8UC1 out with 255 on the centre lines. Pixels on the image border
// are never removed, as in OpenCV; pad the mask by one pixel to thin right up to the edge.
cv::Mat thin_ink(const cv::Mat& ink_mask);

}  // namespace aisketch
