// Reads any raster the project accepts (PNG, JPEG, BMP, TIFF, WebP; gray, colour, CMYK, alpha, 16-bit)
// into 8-bit pixels, refusing bad files with a reason before the decoder sees them.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/input_limits.hpp"

namespace aisketch {

// Width, height and EXIF orientation from the file header alone, so oversized images are refused
// before decoding.
struct ImageHeader {
  std::string format;  // "png", "jpeg", "bmp", "tiff", "webp"
  int width = 0, height = 0;
  int orientation = 1;  // EXIF orientation 1…8 (JPEG and TIFF); 1 means as stored
};
ImageHeader sniff_image_header(const std::string& bytes);

struct ImageReadOptions {
  double max_megapixels = kInputLimits.max_megapixels;
  bool color = false;  // CV_8UC3 BGR when true, CV_8UC1 gray otherwise
};

// Alpha is composited onto white paper and the EXIF orientation is applied.
// Throws InputError naming the file and the reason.
cv::Mat read_image_file(const std::string& path, const ImageReadOptions& options = {});
// The same for bytes already in memory (an upload); `name` only labels the messages.
cv::Mat decode_image_bytes(const std::string& bytes, const std::string& name, const ImageReadOptions& options = {});

// Writes a PNG (.png) or a JPEG (.jpg, .jpeg; quality 95, as cv::imwrite's default) chosen by the
// path's extension; throws std::runtime_error naming the file when it cannot.
void write_image_file(const std::string& path, const cv::Mat& image);

// Turns stored pixels upright for an EXIF orientation value (1…8).
cv::Mat apply_exif_orientation(const cv::Mat& img, int orientation);

}  // namespace aisketch
