#include "vision/synthesis_frame.hpp"

#include <string>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"

namespace aisketch {

void check_synthesis_scale(double scale) {
  if (!(scale >= 0.25 && scale <= 4.0))
    throw InputError("the synthesis scale must be 0.25…4, not " + std::to_string(scale));
}

cv::Mat synthesize_in_frame(const cv::Mat& bgr, double k, const std::function<cv::Mat(const cv::Mat&)>& run) {
  cv::Mat input = bgr;
  if (k != 1.0) cv::resize(bgr, input, {}, k, k, k > 1 ? cv::INTER_CUBIC : cv::INTER_AREA);
  const int w = (input.cols + 7) / 8 * 8, h = (input.rows + 7) / 8 * 8;
  cv::Mat padded;
  cv::copyMakeBorder(input, padded, 0, h - input.rows, 0, w - input.cols, cv::BORDER_REPLICATE);
  const cv::Mat sketch = run(padded)(cv::Rect(0, 0, input.cols, input.rows));
  if (k == 1.0) return sketch.clone();
  cv::Mat out;
  cv::resize(sketch, out, bgr.size(), 0, 0, cv::INTER_LINEAR);
  return out;
}

}  // namespace aisketch
