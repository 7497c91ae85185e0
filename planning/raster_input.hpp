// Reads a raster sketch (any format vision/image_file accepts) as gray, binarizes it and places it on the paper.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/sketch_raster.hpp"

namespace aisketch {

struct RasterInputOptions {
  double max_megapixels = 50.0;
  double threshold = 0.5;  // ink where gray < threshold (the paper binarizes at 0.5)
};

// 8-bit gray with alpha composited onto white paper. Throws InputError naming the file and the reason.
cv::Mat read_gray_image(const std::string& path, const RasterInputOptions& options = {});

// 255 where gray < threshold · 255.
cv::Mat binarize(const cv::Mat& gray, double threshold);

// Places a binary image on the paper: largest uniform scale that fits, centred, aspect kept.
SketchRaster fit_to_paper(const cv::Mat& ink, double paper_width_mm, double paper_height_mm);

}  // namespace aisketch
