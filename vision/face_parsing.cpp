#include "vision/face_parsing.hpp"

namespace aisketch {

const char* face_class_name(int c) {
  static const std::array<const char*, kFaceClassCount> names = {
      "background",  "skin",      "nose",       "glasses", "first_eye", "second_eye", "first_brow",
      "second_brow", "first_ear", "second_ear", "mouth",   "upper_lip", "lower_lip",  "hair",
      "hat",         "earring",   "necklace",   "neck",    "cloth"};
  return c >= 0 && c < kFaceClassCount ? names[std::size_t(c)] : "unknown";
}

cv::Mat colorize_parsing(const cv::Mat& classes) {
  static const std::array<cv::Vec3b, kFaceClassCount> palette = {
      cv::Vec3b(255, 255, 255), cv::Vec3b(128, 178, 230), cv::Vec3b(60, 120, 200), cv::Vec3b(200, 200, 0),
      cv::Vec3b(255, 80, 0),    cv::Vec3b(255, 160, 0),   cv::Vec3b(0, 100, 0),    cv::Vec3b(0, 170, 0),
      cv::Vec3b(180, 0, 180),   cv::Vec3b(230, 100, 230), cv::Vec3b(0, 0, 120),    cv::Vec3b(60, 60, 230),
      cv::Vec3b(0, 0, 200),     cv::Vec3b(40, 40, 40),    cv::Vec3b(100, 100, 0),  cv::Vec3b(0, 255, 255),
      cv::Vec3b(255, 0, 255),   cv::Vec3b(90, 150, 200),  cv::Vec3b(160, 80, 20)};
  cv::Mat out(classes.size(), CV_8UC3);
  for (int y = 0; y < classes.rows; ++y) {
    for (int x = 0; x < classes.cols; ++x) {
      const int c = classes.at<uchar>(y, x);
      out.at<cv::Vec3b>(y, x) = c < kFaceClassCount ? palette[std::size_t(c)] : cv::Vec3b(255, 0, 255);
    }
  }
  return out;
}

cv::Mat class_mask(const cv::Mat& classes, std::initializer_list<int> which) {
  cv::Mat out = cv::Mat::zeros(classes.size(), CV_8UC1);
  for (int c : which) out.setTo(255, classes == c);
  return out;
}

}  // namespace aisketch
