// Reads a raster sketch (PNG, JPEG, BMP, TIFF; gray, RGB or with alpha) safely and binarizes it.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/sketch_raster.hpp"

namespace aisketch {

struct RasterInputOptions {
  double max_megapixels = 50.0;
  double threshold = 0.5;  // ink where gray < threshold (the paper binarizes at 0.5)
};

// Width and height from the file header alone, so oversized images are refused before decoding.
struct ImageHeader {
  std::string format;  // "png", "jpeg", "bmp", "tiff"
  int width = 0, height = 0;
};
ImageHeader sniff_image_header(const std::string& bytes);

// 8-bit gray with alpha composited onto white paper. Throws InputError naming the file and the reason.
cv::Mat read_gray_image(const std::string& path, const RasterInputOptions& options = {});

// 255 where gray < threshold · 255.
cv::Mat binarize(const cv::Mat& gray, double threshold);

// Places a binary image on the paper: largest uniform scale that fits, centred, aspect kept.
SketchRaster fit_to_paper(const cv::Mat& ink, double paper_width_mm, double paper_height_mm);

}  // namespace aisketch
