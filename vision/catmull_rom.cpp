#include "vision/catmull_rom.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

std::vector<cv::Point> catmull_rom_through(const std::vector<cv::Point2d>& p, int steps) {
  std::vector<cv::Point> out;
  if (p.empty()) return out;
  const int n = int(p.size());
  for (int i = 0; i + 1 < n; ++i) {
    const cv::Point2d p0 = p[std::size_t(std::max(0, i - 1))], p1 = p[std::size_t(i)], p2 = p[std::size_t(i + 1)],
                      p3 = p[std::size_t(std::min(n - 1, i + 2))];
    for (int s = 0; s < steps; ++s) {
      const double t = double(s) / steps, t2 = t * t, t3 = t2 * t;
      const cv::Point2d q = 0.5 * ((2.0 * p1) + (p2 - p0) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                                   (3.0 * p1 - p0 - 3.0 * p2 + p3) * t3);
      out.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
    }
  }
  out.emplace_back(int(std::lround(p.back().x)), int(std::lround(p.back().y)));
  return out;
}

}  // namespace aisketch
