#include "planning/stroke_filters.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace aisketch {

int remove_specks(cv::Mat& ink, int min_area_px) {
  if (min_area_px <= 1 || ink.empty()) return 0;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(ink, labels, stats, centroids, 8, CV_32S);
  std::vector<uchar> drop(std::size_t(std::max(n, 1)), 0);
  int removed = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area_px) drop[std::size_t(i)] = 1, ++removed;
  }
  if (removed == 0) return 0;
  for (int y = 0; y < ink.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* p = ink.ptr<uchar>(y);
    for (int x = 0; x < ink.cols; ++x)
      if (drop[std::size_t(l[x])]) p[x] = 0;
  }
  return removed;
}

int drop_short_strokes(std::vector<Stroke>& strokes, double min_mm) {
  if (min_mm <= 0) return 0;
  const auto before = strokes.size();
  strokes.erase(std::remove_if(strokes.begin(), strokes.end(),
                               [&](const Stroke& s) {
                                 double len = s.length();
                                 if (s.closed && s.points.size() > 1) len += (s.points.front() - s.points.back()).norm();
                                 return len < min_mm;
                               }),
                strokes.end());
  return int(before - strokes.size());
}

}  // namespace aisketch
