// GCC 12 sees CGAL::is_simple_2's sweep read a point it has not set (-Wmaybe-uninitialized, at
// CGAL/Polygon_2_algorithms_impl.h:136, only once inlined here at -O2); the sweep sets it before use.
// Ignored for this file alone, which is CGAL's only caller of is_simple.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "planning/cgal_outlines.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aisketch::outlines {

namespace {

// A circular Gaussian along the closed contour; short contours are smoothed less.
std::vector<cv::Point2f> smoothed(const std::vector<cv::Point>& contour, double sigma) {
  const int n = int(contour.size());
  std::vector<cv::Point2f> out(contour.size());
  const int half = std::min((n - 1) / 2, int(std::ceil(3.0 * sigma)));
  std::vector<double> w(std::size_t(half) + 1);
  for (int k = 0; k <= half; ++k) w[std::size_t(k)] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (int i = 0; i < n; ++i) {
    double x = 0, y = 0, total = 0;
    for (int k = -half; k <= half; ++k) {
      const cv::Point& q = contour[std::size_t(((i + k) % n + n) % n)];
      const double wk = w[std::size_t(std::abs(k))];
      x += wk * q.x, y += wk * q.y, total += wk;
    }
    out[std::size_t(i)] = cv::Point2f(float(x / total), float(y / total));
  }
  return out;
}

std::optional<Polygon> simple_polygon(const std::vector<cv::Point2f>& points, double simplify_px, bool ccw) {
  std::vector<cv::Point2f> simple;
  cv::approxPolyDP(points, simple, simplify_px, true);
  if (simple.size() < 3) return std::nullopt;
  Polygon p;
  for (const cv::Point2f& q : simple) p.push_back(K::Point_2(double(q.x) + 0.5, double(q.y) + 0.5));
  if (!p.is_simple() || p.area() == 0) return std::nullopt;
  if (p.is_counterclockwise_oriented() != ccw) p.reverse_orientation();
  return p;
}

}  // namespace

std::optional<Polygon> to_polygon(const std::vector<cv::Point>& contour, const OutlineOptions& o, bool ccw) {
  if (o.smooth_px > 0 && contour.size() >= 8) {
    if (auto p = simple_polygon(smoothed(contour, o.smooth_px), o.simplify_px, ccw)) return p;
  }
  std::vector<cv::Point2f> raw(contour.begin(), contour.end());
  return simple_polygon(raw, o.simplify_px, ccw);
}

bool valid_with_holes(const Polygon& outer, const std::vector<Polygon>& holes) {
  auto crosses = [](const Polygon& a, const Polygon& b) {
    for (auto ea = a.edges_begin(); ea != a.edges_end(); ++ea)
      for (auto eb = b.edges_begin(); eb != b.edges_end(); ++eb)
        if (CGAL::do_intersect(*ea, *eb)) return true;
    return false;
  };
  for (std::size_t i = 0; i < holes.size(); ++i) {
    if (outer.bounded_side(holes[i][0]) != CGAL::ON_BOUNDED_SIDE || crosses(outer, holes[i])) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (crosses(holes[i], holes[j]) || holes[j].bounded_side(holes[i][0]) != CGAL::ON_UNBOUNDED_SIDE) return false;
  }
  return true;
}

bool component_outlines(const cv::Mat& component, const OutlineOptions& options, std::vector<PolygonWithHoles>& out) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(component, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  for (std::size_t c = 0; c < contours.size(); ++c) {
    if (hierarchy[c][3] >= 0) continue;  // holes go with their outline
    const auto outer = to_polygon(contours[c], options, true);
    if (!outer) return false;
    std::vector<Polygon> holes;
    for (int h = hierarchy[c][2]; h >= 0; h = hierarchy[std::size_t(h)][0]) {
      const auto hole = to_polygon(contours[std::size_t(h)], options, false);
      if (hole)
        holes.push_back(*hole);
      else if (cv::contourArea(contours[std::size_t(h)]) > 2.0)
        return false;  // a real hole that will not make a polygon
    }
    if (!valid_with_holes(*outer, holes)) return false;
    out.emplace_back(*outer, holes.begin(), holes.end());
  }
  return true;
}

}  // namespace aisketch::outlines
