#include "vision/structure_tensor.hpp"

#include <opencv2/imgproc.hpp>

namespace aisketch {

StructureTensor structure_tensor(const cv::Mat& gray, double sigma) {
  cv::Mat gx, gy;
  cv::Sobel(gray, gx, CV_32F, 1, 0, 3);
  cv::Sobel(gray, gy, CV_32F, 0, 1, 3);
  StructureTensor t{gx.mul(gx), gx.mul(gy), gy.mul(gy)};
  cv::GaussianBlur(t.xx, t.xx, {0, 0}, sigma);
  cv::GaussianBlur(t.xy, t.xy, {0, 0}, sigma);
  cv::GaussianBlur(t.yy, t.yy, {0, 0}, sigma);
  return t;
}

}  // namespace aisketch
