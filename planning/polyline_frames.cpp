#include "planning/polyline_frames.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aisketch {

Vec2 end_direction(const std::vector<Vec2>& points, bool at_back, double over_mm) {
  if (points.size() < 2) return Vec2::Zero();
  const std::size_t n = points.size();
  auto at = [&](std::size_t k) -> const Vec2& { return at_back ? points[n - 1 - k] : points[k]; };
  const Vec2& tip = at(0);
  double walked = 0.0;
  Vec2 from = at(1);
  for (std::size_t k = 1; k < n; ++k) {
    walked += (at(k) - at(k - 1)).norm();
    from = at(k);
    if (walked >= over_mm) break;
  }
  const Vec2 d = tip - from;
  const double len = d.norm();
  return len > 1e-9 ? Vec2(d / len) : Vec2(Vec2::Zero());
}

std::vector<PolylineSample> resample_polyline(const std::vector<Vec2>& points, bool closed, double step_mm) {
  std::vector<PolylineSample> out;
  if (points.empty()) return out;
  std::vector<Vec2> path = points;
  if (closed && points.size() > 2) path.push_back(points.front());
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  if (total <= 1e-9 || step_mm <= 0) return {{path.front(), Vec2::Zero(), 0.0}};
  const int steps = std::max(1, int(std::ceil(total / step_mm)));
  const double step = total / steps;
  std::size_t seg = 0;
  double seg_start = 0.0;
  for (int k = 0; k <= steps; ++k) {
    if (closed && k == steps) break;  // the first sample again
    const double s = std::min(total, k * step);
    while (seg + 2 < path.size() && seg_start + (path[seg + 1] - path[seg]).norm() < s) {
      seg_start += (path[seg + 1] - path[seg]).norm();
      ++seg;
    }
    // The segment under s (skipping zero-length ones for the tangent).
    const Vec2 d = path[seg + 1] - path[seg];
    const double len = d.norm();
    const double t = len > 1e-12 ? std::clamp((s - seg_start) / len, 0.0, 1.0) : 0.0;
    Vec2 tangent = len > 1e-12 ? Vec2(d / len) : Vec2(Vec2::Zero());
    out.push_back({path[seg] + d * t, tangent, s});
  }
  // Zero-length segments leave zero tangents: borrow a neighbour's.
  for (std::size_t i = 1; i < out.size(); ++i)
    if (out[i].tangent.isZero()) out[i].tangent = out[i - 1].tangent;
  for (std::size_t i = out.size() - 1; i-- > 0;)
    if (out[i].tangent.isZero()) out[i].tangent = out[i + 1].tangent;
  return out;
}

std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& points, bool closed, double tolerance_mm) {
  if (points.size() < 3 || tolerance_mm <= 0) return points;
  // approxPolyDP takes 32-bit points: work in micrometres around the first point to keep precision.
  const Vec2 o = points.front();
  std::vector<cv::Point2f> scaled;
  scaled.reserve(points.size());
  for (const Vec2& p : points) scaled.emplace_back(float((p.x() - o.x()) * 1000.0), float((p.y() - o.y()) * 1000.0));
  std::vector<cv::Point2f> simple;
  cv::approxPolyDP(scaled, simple, tolerance_mm * 1000.0, closed);
  std::vector<Vec2> out;
  out.reserve(simple.size());
  for (const auto& q : simple) out.emplace_back(o.x() + q.x / 1000.0, o.y() + q.y / 1000.0);
  if (!closed) {
    out.front() = points.front();
    out.back() = points.back();
  }
  return out;
}

}  // namespace aisketch
