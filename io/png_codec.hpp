// PNG decoding and encoding with libpng directly, so the aisketch binary does not load OpenCV's
// imgcodecs (which pulls in GDAL, GDCM and about a hundred more libraries, a noticeable share of
// every cold start). Pixels match cv::imdecode(IMREAD_UNCHANGED) and cv::imencode(".png") exactly.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace aisketch {

// The stored pixels as cv::imdecode(IMREAD_UNCHANGED) gives them: CV_8U or CV_16U; 1 channel for
// gray, 3 (BGR) for colour and palettes, 4 (BGRA) with an alpha channel or a tRNS chunk; bit depths
// below 8 expanded. An empty Mat when the data is not a decodable PNG.
cv::Mat decode_png(const std::string& bytes);

// A PNG of an 8- or 16-bit image with 1, 3 (BGR) or 4 (BGRA) channels, tuned for speed as OpenCV's
// default is (sub filter, zlib level 1, RLE strategy). Throws std::invalid_argument for other types.
std::string encode_png(const cv::Mat& image);

}  // namespace aisketch
