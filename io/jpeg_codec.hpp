// JPEG decoding and encoding with libjpeg(-turbo) directly, for the same reason as io/png_codec: the
// aisketch binary does not load OpenCV's imgcodecs. Pixels match cv::imdecode(IMREAD_UNCHANGED), which
// uses the same library with the same settings.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace aisketch {

// CV_8UC1 for a gray JPEG, CV_8UC3 (BGR) for a colour one; EXIF orientation is not applied. An empty
// Mat when the data cannot be decoded, and for CMYK/YCCK JPEGs, which set *other_colours
// (decode_image_bytes hands those to OpenCV, whose conversion they follow).
cv::Mat decode_jpeg(const std::string& bytes, bool* other_colours = nullptr);

// A baseline JPEG of a CV_8UC1 or CV_8UC3 (BGR) image at quality 1…100.
std::string encode_jpeg(const cv::Mat& image, int quality);

}  // namespace aisketch
