#include "planning/polyline_frames.hpp"

#include <algorithm>
#include <cmath>

#include "core/segment_douglas_peucker.hpp"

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

namespace {

// Douglas–Peucker on points[first..last] (both kept) within the tolerance and, with chord_ratio > 0,
// that share of each chord's length: marks the vertices to keep.
void mark_kept(const std::vector<Vec2>& points, std::size_t first, std::size_t last, double tolerance,
               double chord_ratio, std::vector<char>& keep) {
  mark_douglas_peucker(
      points, first, last,
      [&](std::size_t a, std::size_t b) {
        return chord_ratio > 0 ? std::min(tolerance, chord_ratio * (points[b] - points[a]).norm()) : tolerance;
      },
      keep);
}

}  // namespace

std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& points, bool closed, double tolerance_mm,
                                    double chord_ratio) {
  if (points.size() < 3 || tolerance_mm <= 0) return points;
  const std::size_t n = points.size();
  std::vector<char> keep(n, 0);
  keep[0] = 1;
  if (closed) {
    // Around a loop: the first point and the one farthest from it split it into two open runs.
    std::size_t far = 1;
    for (std::size_t k = 1; k < n; ++k)
      if ((points[k] - points[0]).squaredNorm() > (points[far] - points[0]).squaredNorm()) far = k;
    keep[far] = 1;
    std::vector<Vec2> ring = points;
    ring.push_back(points.front());
    std::vector<char> ring_keep(n + 1, 0);
    mark_kept(ring, 0, far, tolerance_mm, chord_ratio, ring_keep);
    mark_kept(ring, far, n, tolerance_mm, chord_ratio, ring_keep);
    for (std::size_t k = 0; k < n; ++k) keep[k] = keep[k] || ring_keep[k];
  } else {
    keep[n - 1] = 1;
    mark_kept(points, 0, n - 1, tolerance_mm, chord_ratio, keep);
  }
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(points[k]);
  if (closed && out.size() < 3) return points;  // a loop too small to fit stays as it is
  return out;
}

}  // namespace aisketch
