#include "planning/cgal_outlines.hpp"

#include <opencv2/imgproc.hpp>

namespace aisketch::outlines {

std::optional<Polygon> to_polygon(const std::vector<cv::Point>& contour, double simplify_px, bool ccw) {
  std::vector<cv::Point> simple;
  cv::approxPolyDP(contour, simple, simplify_px, true);
  if (simple.size() < 3) return std::nullopt;
  Polygon p;
  for (const cv::Point& q : simple) p.push_back(K::Point_2(q.x + 0.5, q.y + 0.5));
  if (!p.is_simple() || p.area() == 0) return std::nullopt;
  if (p.is_counterclockwise_oriented() != ccw) p.reverse_orientation();
  return p;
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

bool component_outlines(const cv::Mat& component, double simplify_px, std::vector<PolygonWithHoles>& out) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(component, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  for (std::size_t c = 0; c < contours.size(); ++c) {
    if (hierarchy[c][3] >= 0) continue;  // holes go with their outline
    const auto outer = to_polygon(contours[c], simplify_px, true);
    if (!outer) return false;
    std::vector<Polygon> holes;
    for (int h = hierarchy[c][2]; h >= 0; h = hierarchy[std::size_t(h)][0]) {
      const auto hole = to_polygon(contours[std::size_t(h)], simplify_px, false);
      if (hole) holes.push_back(*hole);
      else if (cv::contourArea(contours[std::size_t(h)]) > 2.0) return false;  // a real hole that will not make a polygon
    }
    if (!valid_with_holes(*outer, holes)) return false;
    out.emplace_back(*outer, holes.begin(), holes.end());
  }
  return true;
}

}  // namespace aisketch::outlines
