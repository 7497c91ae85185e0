#include "vision/portrait_masks.hpp"

#include <opencv2/imgproc.hpp>

#include "vision/face_parsing.hpp"

namespace aisketch {

cv::Mat remove_background(const cv::Mat& bgr, const cv::Mat& classes) {
  cv::Mat alpha;
  cv::Mat(classes != kBackground).convertTo(alpha, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(alpha, alpha, cv::Size(3, 3), 0);
  cv::Mat a3, f;
  cv::cvtColor(alpha, a3, cv::COLOR_GRAY2BGR);
  bgr.convertTo(f, CV_32FC3);
  cv::Mat out = f.mul(a3) + (cv::Scalar::all(1.0) - a3) * 255.0;
  cv::Mat result;
  out.convertTo(result, CV_8UC3);
  return result;
}

double background_clutter(const cv::Mat& bgr, const cv::Mat& classes) {
  cv::Mat gray, edges, background = classes == kBackground;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::Canny(gray, edges, 50, 150);
  cv::erode(background, background, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));  // not the silhouette itself
  const int n = cv::countNonZero(background);
  return n > 0 ? cv::countNonZero(edges & background) / double(n) : 0.0;
}

cv::Mat sparsity_mask(const cv::Mat& classes, const SparsityMaskOptions& options) {
  cv::Mat ones = class_mask(classes, {kBackground, kSkin, kFirstEar, kSecondEar, kHair, kHat, kNeck, kCloth});
  // A boundary is a pixel whose 3×3 neighbourhood holds more than one class.
  cv::Mat lo, hi;
  cv::erode(classes, lo, cv::Mat());
  cv::dilate(classes, hi, cv::Mat());
  ones.setTo(0, lo != hi);
  if (options.erosion_px > 0) {
    const int k = 2 * options.erosion_px + 1;
    cv::erode(ones, ones, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}), {-1, -1}, 1, cv::BORDER_REPLICATE);
  }
  return ones;
}

}  // namespace aisketch
