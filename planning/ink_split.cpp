#include "planning/ink_split.hpp"

#include <opencv2/imgproc.hpp>

namespace aisketch {

InkSplit split_ink(const cv::Mat& ink, double brush_px, double mark_width_brushes, double max_elongation,
                   int min_mark_area_px) {
  CV_Assert(ink.type() == CV_8UC1);
  InkSplit out;
  out.marks = cv::Mat::zeros(ink.size(), CV_8UC1);
  const double radius = 0.5 * mark_width_brushes * brush_px;  // the disc that must fit
  if (radius < 1.0 || cv::countNonZero(ink) == 0) {
    out.lines = ink.clone();
    return out;
  }
  // Distance to paper, with paper beyond the border (a line along the border stays a line).
  cv::Mat padded, dist;
  const int pad = int(std::ceil(radius)) + 1;
  cv::copyMakeBorder(ink, padded, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat core = dist > radius;
  // Opening = the core grown back by the disc, kept inside the ink.
  const int k = 2 * int(std::ceil(radius)) + 1;
  cv::Mat grown;
  cv::dilate(core, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  grown = grown(cv::Rect(pad, pad, ink.cols, ink.rows)) & ink;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(grown, labels, stats, centroids, 8, CV_32S);
  const int min_area = std::max(min_mark_area_px, int(std::ceil(brush_px * brush_px)));
  const cv::Mat inner = dist(cv::Rect(pad, pad, ink.cols, ink.rows));
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    // Blobs only: a thick but long line keeps its centre line (splitting it would cost lifts).
    const cv::Mat member = labels == i;
    double deepest = 0;
    cv::minMaxLoc(inner, nullptr, &deepest, nullptr, nullptr, member);
    if (area > max_elongation * CV_PI * deepest * deepest) continue;
    out.marks.setTo(255, member);
    ++out.mark_count;
  }
  if (out.mark_count > 0) {
    // The opening's rim misses a pixel or two of the mark's edge; they belong to it, not to the lines.
    cv::Mat rim;
    cv::dilate(out.marks, rim, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    out.marks = rim & ink;
  }
  out.lines = ink & ~out.marks;
  return out;
}

}  // namespace aisketch
