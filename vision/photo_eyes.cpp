#include "vision/photo_eyes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vision/catmull_rom.hpp"

namespace aisketch {

std::array<PhotoEye, 2> draw_photo_eyes(cv::Mat& sketch, const cv::Mat& aligned_bgr, const FaceLandmarks& lm,
                                        const PhotoEyeOptions& o) {
  std::array<PhotoEye, 2> eyes{};
  if (sketch.empty() || sketch.type() != CV_8UC1 || aligned_bgr.size() != sketch.size()) return eyes;
  if (aligned_bgr.depth() != CV_8U || (aligned_bgr.channels() != 3 && aligned_bgr.channels() != 1)) return eyes;
  cv::Mat gray = aligned_bgr;
  if (aligned_bgr.channels() == 3) cv::cvtColor(aligned_bgr, gray, cv::COLOR_BGR2GRAY);
  const cv::Rect frame(0, 0, sketch.cols, sketch.rows);
  for (int e = 0; e < 2; ++e) {
    const int first = e == 0 ? 36 : 42;
    std::vector<cv::Point2d> p;
    for (int k = 0; k < 6; ++k) p.push_back(lm.points[std::size_t(first + k)]);
    const double width = cv::norm(p[3] - p[0]);
    const double opening = 0.5 * (cv::norm(p[1] - p[5]) + cv::norm(p[2] - p[4]));
    if (!(width >= o.min_width_px) || opening < o.min_opening * width) continue;
    // Grow along the corner-to-corner axis and across it.
    const cv::Point2d mid = 0.5 * (p[0] + p[3]), axis = (p[3] - p[0]) / width, across(-axis.y, axis.x);
    for (cv::Point2d& q : p) {
      const cv::Point2d d = q - mid;
      q = mid + axis * (d.dot(axis) * o.grow_width) + across * (d.dot(across) * o.grow_height);
    }
    const std::vector<cv::Point> upper = catmull_rom_through({p[0], p[1], p[2], p[3]}, 8);
    const std::vector<cv::Point> lower = catmull_rom_through({p[3], p[4], p[5], p[0]}, 8);
    std::vector<cv::Point> almond(upper);
    almond.insert(almond.end(), lower.begin() + 1, lower.end() - 1);
    const int r = std::max(2, int(std::lround(o.iris_radius * width)));
    const int rim = std::max(2, int(std::lround(o.clear_rim * width)));
    const cv::Rect box =
        (cv::boundingRect(almond) + cv::Size(2 * (r + rim), 2 * (r + rim)) - cv::Point(r + rim, r + rim)) & frame;
    if (box.area() == 0) continue;
    cv::Mat inside = cv::Mat::zeros(box.size(), CV_8UC1);
    std::vector<cv::Point> local;
    for (const cv::Point& q : almond) local.push_back(q - box.tl());
    cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{local}, cv::Scalar(255));
    if (cv::countNonZero(inside) == 0) continue;
    // The iris: the disk of radius r whose part inside the eye is darkest on average.
    const cv::Mat g = gray(box);
    double best = std::numeric_limits<double>::max();
    cv::Point centre(-1, -1);
    for (int y = 0; y < box.height; ++y)
      for (int x = 0; x < box.width; ++x) {
        if (!inside.at<uchar>(y, x)) continue;
        double sum = 0;
        int n = 0;
        for (int dy = -r; dy <= r; ++dy) {
          const int yy = y + dy;
          if (yy < 0 || yy >= box.height) continue;
          const int span = int(std::sqrt(double(r * r - dy * dy)));
          for (int xx = std::max(0, x - span); xx <= std::min(box.width - 1, x + span); ++xx)
            if (inside.at<uchar>(yy, xx)) sum += g.at<uchar>(yy, xx), ++n;
        }
        // Disks mostly outside the eye are not the iris: count only those covering a third of it.
        if (n * 3 < int(std::lround(M_PI * r * r))) continue;
        if (sum / n < best) best = sum / n, centre = {x, y};
      }
    // Clear what synthesis drew there, then the lids and the iris.
    cv::Mat cleared;
    cv::dilate(inside, cleared, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * rim + 1, 2 * rim + 1}));
    sketch(box).setTo(255, cleared);
    const int upper_w = std::max(2, int(std::lround(o.upper_lid * width)));
    const int lower_w = std::max(1, int(std::lround(o.lower_lid * width)));
    cv::polylines(sketch, std::vector<std::vector<cv::Point>>{upper}, false, cv::Scalar(0), upper_w, cv::LINE_8);
    cv::polylines(sketch, std::vector<std::vector<cv::Point>>{lower}, false, cv::Scalar(0), lower_w, cv::LINE_8);
    if (centre.x < 0) {  // no disk fits: the eye's middle
      const cv::Point2d m = e == 0 ? lm.first_eye() : lm.second_eye();
      centre = cv::Point(int(std::lround(m.x)), int(std::lround(m.y))) - box.tl();
    }
    cv::Mat iris = cv::Mat::zeros(box.size(), CV_8UC1);
    cv::circle(iris, centre, r, cv::Scalar(255), -1, cv::LINE_8);
    sketch(box).setTo(0, iris & inside);
    eyes[std::size_t(e)] = {true, cv::Point2d(centre + box.tl()), double(r)};
  }
  return eyes;
}

}  // namespace aisketch
