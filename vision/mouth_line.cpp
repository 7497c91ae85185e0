#include "vision/mouth_line.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace aisketch {

bool draw_mouth_line(cv::Mat& sketch, const FaceLandmarks& lm, const MouthLineOptions& o) {
  if (sketch.empty() || sketch.type() != CV_8UC1) return false;
  const auto& p = lm.points;
  const double width = cv::norm(p[54] - p[48]);
  if (!(width >= o.min_width_px)) return false;
  const double opening = (cv::norm(p[61] - p[67]) + cv::norm(p[62] - p[66]) + cv::norm(p[63] - p[65])) / 3.0;
  if (opening > o.max_opening * width) return false;
  // Corner, the three inner midpoints, corner; then a Catmull–Rom curve through them.
  const std::vector<cv::Point2d> knots = {p[48], 0.5 * (p[61] + p[67]), 0.5 * (p[62] + p[66]), 0.5 * (p[63] + p[65]),
                                          p[54]};
  std::vector<cv::Point> curve;
  const int n = int(knots.size()), steps = 10;
  for (int i = 0; i + 1 < n; ++i) {
    const cv::Point2d k0 = knots[std::size_t(std::max(0, i - 1))], k1 = knots[std::size_t(i)],
                      k2 = knots[std::size_t(i + 1)], k3 = knots[std::size_t(std::min(n - 1, i + 2))];
    for (int s = 0; s < steps; ++s) {
      const double t = double(s) / steps, t2 = t * t, t3 = t2 * t;
      const cv::Point2d q = 0.5 * ((2.0 * k1) + (k2 - k0) * t + (2.0 * k0 - 5.0 * k1 + 4.0 * k2 - k3) * t2 +
                                   (3.0 * k1 - k0 - 3.0 * k2 + k3) * t3);
      curve.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
    }
  }
  curve.emplace_back(int(std::lround(knots.back().x)), int(std::lround(knots.back().y)));
  const int band = std::max(2, int(std::lround(o.band * width)));
  const int line = std::max(2, int(std::lround(o.line_width * width)));
  cv::Mat clear = cv::Mat::zeros(sketch.size(), CV_8UC1);
  cv::polylines(clear, std::vector<std::vector<cv::Point>>{curve}, false, cv::Scalar(255), 2 * band + 1, cv::LINE_8);
  sketch.setTo(255, clear);
  cv::polylines(sketch, std::vector<std::vector<cv::Point>>{curve}, false, cv::Scalar(0), line, cv::LINE_8);
  return true;
}

}  // namespace aisketch
