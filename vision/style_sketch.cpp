#include "vision/style_sketch.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "io/image_file.hpp"

namespace aisketch {

namespace fs = std::filesystem;

cv::Mat load_style_sketch(const fs::path& path, int max_side) {
  cv::Mat gray = read_image_file(path.string(), {kInputLimits.max_megapixels, false});
  if (gray.cols < 32 || gray.rows < 32)
    throw InputError("style sketch '" + path.string() + "' is " + std::to_string(gray.cols) + "x" +
                     std::to_string(gray.rows) + " px; at least 32x32 is needed");
  const double s = double(max_side) / std::max(gray.cols, gray.rows);
  if (s < 1) cv::resize(gray, gray, {}, s, s, cv::INTER_AREA);
  cv::Mat bin = binary_picture(gray, 0.5);
  const double ink = 1.0 - cv::countNonZero(bin) / double(bin.total());
  if (ink < 0.002) throw InputError("style sketch '" + path.string() + "' is blank: it has no dark lines");
  if (ink > 0.9)
    throw InputError("style sketch '" + path.string() + "' is almost all ink; a style needs lines on paper");
  return bin;
}

}  // namespace aisketch
