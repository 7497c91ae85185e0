#include "planning/ink_coverage.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

double off_ink_px(const SketchRaster& sketch, const Vec2& a_mm, const Vec2& b_mm) {
  const cv::Mat& ink = sketch.ink;
  auto near_ink = [&](int x, int y) {
    for (int yy = std::max(0, y - 1); yy <= std::min(ink.rows - 1, y + 1); ++yy)
      for (int xx = std::max(0, x - 1); xx <= std::min(ink.cols - 1, x + 1); ++xx)
        if (ink.at<uchar>(yy, xx)) return true;
    return false;
  };
  const Vec2 a = sketch.mm_to_px(a_mm), b = sketch.mm_to_px(b_mm);
  const double len = (b - a).norm();
  const int steps = std::max(1, int(std::ceil(len / 0.5)));
  int off = 0;
  for (int j = 0; j <= steps; ++j) {
    const Vec2 p = a + (b - a) * (double(j) / steps);
    const int x = int(std::floor(p.x())), y = int(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= ink.cols || y >= ink.rows || !near_ink(x, y)) ++off;
  }
  return off * len / (steps + 1);
}

}  // namespace aisketch
