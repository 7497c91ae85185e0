// Reads a raster sketch (any format io/image_file accepts) as gray, and places an ink mask
// (core/ink_mask.hpp) on the paper.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/input_limits.hpp"
#include "core/sketch_raster.hpp"

namespace aisketch {

struct RasterInputOptions {
  double max_megapixels = kInputLimits.max_megapixels;
  double threshold = 0.5;  // ink where gray < threshold (the paper binarizes at 0.5)
};

// 8-bit gray with alpha composited onto white paper. Throws InputError naming the file and the reason.
cv::Mat read_gray_image(const std::string& path, const RasterInputOptions& options = {});

// Places a binary image on the paper: largest uniform scale that fits, centred, aspect kept.
SketchRaster fit_to_paper(const cv::Mat& ink, double paper_width_mm, double paper_height_mm);

}  // namespace aisketch
