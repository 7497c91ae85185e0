#include "vision/synthesis/brow_patches.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aisketch {

cv::Rect brow_box(const FaceLandmarks& lm, int brow) {
  const int first = brow == 0 ? 17 : 22;
  double x0 = 1e18, x1 = -1e18, cx = 0, cy = 0;
  for (int i = first; i < first + 5; ++i) {
    x0 = std::min(x0, lm.points[std::size_t(i)].x), x1 = std::max(x1, lm.points[std::size_t(i)].x);
    cx += lm.points[std::size_t(i)].x / 5, cy += lm.points[std::size_t(i)].y / 5;
  }
  // Centred a little above the brow's points so the eye below stays mostly outside.
  const double w = x1 - x0;
  const int side = std::max(8, int(std::lround(1.2 * w)));
  return {int(std::lround(cx - side / 2.0)), int(std::lround(cy - 0.12 * w - side / 2.0)), side, side};
}

cv::Mat cut_patch(const cv::Mat& image, const cv::Rect& box, int side) {
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else
    gray = image;
  cv::Mat patch(box.size(), CV_8UC1, cv::Scalar(255));
  const cv::Rect inside = box & cv::Rect(0, 0, gray.cols, gray.rows);
  if (inside.area() > 0) gray(inside).copyTo(patch(inside - box.tl()));
  cv::Mat out;
  cv::resize(patch, out, {side, side}, 0, 0, box.width > side ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

cv::Mat normalize_photo_patch(const cv::Mat& gray_patch) {
  cv::Scalar mean, sd;
  cv::meanStdDev(gray_patch, mean, sd);
  cv::Mat f;
  gray_patch.convertTo(f, CV_32F, 1.0 / std::max(1.0, sd[0]), -mean[0] / std::max(1.0, sd[0]));
  cv::min(cv::max(f, -3.0), 3.0, f);
  return f / 3.0;
}

}  // namespace aisketch
