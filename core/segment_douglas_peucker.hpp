// Douglas–Peucker by the distance to the segment, not to its line (cv::approxPolyDP's), so a
// hairpin that runs back past a segment's end is not cut off. Shared by the clean-up's stroke fit
// (planning/polyline_frames, 2-D paper mm) and the firmware writer's line merging
// (robot/firmware_feeds, 3-D robot mm).
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace aisketch {

// Distance from p to the segment a–b (to a when they coincide).
template <class V>
double distance_to_segment(const V& p, const V& a, const V& b) {
  const V d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// Marks in `keep` (indexed as `points`) the vertices of points[first..last] to keep so that every
// dropped vertex lies within allowed(a, b) of the chord points[a]–points[b] that replaces it. The
// ends themselves are the caller's to mark.
template <class V, class Allowed, class Keep>
void mark_douglas_peucker(const std::vector<V>& points, std::size_t first, std::size_t last, const Allowed& allowed,
                          Keep& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t k = a + 1; k < b; ++k) {
      const double d = distance_to_segment(points[k], points[a], points[b]);
      if (d > worst) worst = d, at = k;
    }
    if (worst > allowed(a, b)) {
      keep[at] = true;
      todo.emplace_back(a, at);
      todo.emplace_back(at, b);
    }
  }
}

}  // namespace aisketch
