#include "planning/stroke_ends.hpp"

#include <algorithm>

namespace aisketch {

namespace {

// The points of `p` from arc length `from` to the end (the cut point interpolated).
std::vector<Vec2> cut_front(const std::vector<Vec2>& p, double from) {
  double walked = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double seg = (p[i] - p[i - 1]).norm();
    if (walked + seg > from) {
      std::vector<Vec2> out;
      const double t = seg > 0 ? (from - walked) / seg : 0.0;
      out.push_back(p[i - 1] + t * (p[i] - p[i - 1]));
      if ((p[i] - out.back()).norm() > 1e-9) out.push_back(p[i]);
      out.insert(out.end(), p.begin() + std::ptrdiff_t(i) + 1, p.end());
      return out;
    }
    walked += seg;
  }
  return {p.back()};
}

}  // namespace

double polyline_length(const std::vector<Vec2>& p) {
  double total = 0;
  for (std::size_t i = 1; i < p.size(); ++i) total += (p[i] - p[i - 1]).norm();
  return total;
}

std::vector<Vec2> trim_polyline(const std::vector<Vec2>& points, double front_mm, double back_mm) {
  if (points.size() < 2) return points;
  const double third = polyline_length(points) / 3.0;
  front_mm = std::clamp(front_mm, 0.0, third);
  back_mm = std::clamp(back_mm, 0.0, third);
  std::vector<Vec2> p = front_mm > 0 ? cut_front(points, front_mm) : points;
  if (back_mm > 0) {
    std::reverse(p.begin(), p.end());
    p = cut_front(p, back_mm);
    std::reverse(p.begin(), p.end());
  }
  if (p.size() == 1) p.push_back(p.front());
  return p;
}

void retract_tips(StrokeGraph& graph, const SketchRaster& sketch, double mm, const cv::Mat& keep_tips) {
  std::vector<int> degree(graph.nodes.size(), 0);
  for (const auto& e : graph.edges) ++degree[std::size_t(e.a)], ++degree[std::size_t(e.b)];
  auto is_tip = [&](int node) {
    if (degree[std::size_t(node)] != 1) return false;
    if (keep_tips.empty()) return true;
    const Vec2 px = sketch.mm_to_px(graph.nodes[std::size_t(node)]);
    const int x = int(px.x()), y = int(px.y());
    return x < 0 || y < 0 || x >= keep_tips.cols || y >= keep_tips.rows || keep_tips.at<uchar>(y, x) == 0;
  };
  for (auto& e : graph.edges) {
    const bool a = is_tip(e.a), b = e.a != e.b && is_tip(e.b);
    if (!a && !b) continue;
    e.points = trim_polyline(e.points, a ? mm : 0.0, b ? mm : 0.0);
    if (a) graph.nodes[std::size_t(e.a)] = e.points.front();
    if (b) graph.nodes[std::size_t(e.b)] = e.points.back();
  }
}

}  // namespace aisketch
