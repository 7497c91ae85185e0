// The decoder of last resort: OpenCV's imgcodecs, loaded with dlopen on first use, for what
// io/png_codec and io/jpeg_codec do not read (BMP, TIFF, WebP, CMYK JPEG). Loading it is slow (it
// pulls in GDAL, GDCM and a hundred more libraries), which only those inputs pay.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace aisketch {

// cv::imdecode(bytes, IMREAD_UNCHANGED); an empty Mat when the data cannot be decoded. Throws
// std::runtime_error when the library cannot be loaded.
cv::Mat decode_with_opencv(const std::string& bytes);

}  // namespace aisketch
