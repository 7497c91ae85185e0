#include "vision/mouth_line.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vision/catmull_rom.hpp"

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
  const std::vector<cv::Point> curve = catmull_rom_through(knots, 10);
  const int band = std::max(2, int(std::lround(o.band * width)));
  const int line = std::max(2, int(std::lround(o.line_width * width)));
  cv::Mat clear = cv::Mat::zeros(sketch.size(), CV_8UC1);
  cv::polylines(clear, std::vector<std::vector<cv::Point>>{curve}, false, cv::Scalar(255), 2 * band + 1, cv::LINE_8);
  sketch.setTo(255, clear);
  cv::polylines(sketch, std::vector<std::vector<cv::Point>>{curve}, false, cv::Scalar(0), line, cv::LINE_8);
  return true;
}

}  // namespace aisketch
