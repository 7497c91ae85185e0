#include "core/ink_mask.hpp"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace aisketch {

cv::Mat ink_mask(const cv::Mat& gray, double threshold) {
  cv::Mat ink;
  cv::compare(gray, cv::Scalar(threshold * 255.0), ink, cv::CMP_LT);
  return ink;
}

cv::Mat sketch_picture(const cv::Mat& ink_mask) {
  cv::Mat picture;
  cv::compare(ink_mask, cv::Scalar(0), picture, cv::CMP_EQ);
  return picture;
}

cv::Mat binary_picture(const cv::Mat& gray, double threshold) { return sketch_picture(ink_mask(gray, threshold)); }

int remove_ink_specks(cv::Mat& ink, int min_area_px) {
  if (min_area_px <= 1 || ink.empty()) return 0;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(ink, labels, stats, centroids, 8, CV_32S);
  std::vector<uchar> drop(std::size_t(std::max(n, 1)), 0);
  int removed = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area_px) drop[std::size_t(i)] = 1, ++removed;
  if (removed > 0) clear_labelled(ink, labels, drop);
  return removed;
}

void clear_labelled(cv::Mat& mask, const cv::Mat& labels, const std::vector<uchar>& drop) {
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* p = mask.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x)
      if (drop[std::size_t(l[x])]) p[x] = 0;
  }
}

}  // namespace aisketch
