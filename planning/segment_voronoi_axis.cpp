#include "planning/axis_sources.hpp"

#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>

#include <cmath>
#include <unordered_map>
#include <utility>

namespace aisketch {

// Edges between a segment and its own endpoint (the perpendiculars from reflex corners) and edges that
// reach the outline (radius 0, at convex corners) are not part of the medial axis; parabolic arcs
// become straight edges between their Voronoi vertices (the outline's vertices are about a pixel apart).
bool add_segment_voronoi_axis(const outlines::PolygonWithHoles& shape, AxisGraph& g) {
  using Gt = CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<outlines::K, CGAL::Field_with_sqrt_tag>;
  using Sdg = CGAL::Segment_Delaunay_graph_2<Gt>;
  std::vector<Gt::Point_2> points;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  auto add_ring = [&](const outlines::Polygon& ring) {
    const std::size_t first = points.size();
    for (auto v = ring.vertices_begin(); v != ring.vertices_end(); ++v) points.emplace_back(v->x(), v->y());
    for (std::size_t k = first; k < points.size(); ++k) segments.emplace_back(k, k + 1 < points.size() ? k + 1 : first);
  };
  add_ring(shape.outer_boundary());
  for (auto h = shape.holes_begin(); h != shape.holes_end(); ++h) add_ring(*h);
  Sdg sdg;
  sdg.insert_segments(points, segments.begin(), segments.end());
  if (sdg.number_of_vertices() < 3) return false;

  auto inside = [&](const Gt::Point_2& p) {
    if (shape.outer_boundary().bounded_side(p) != CGAL::ON_BOUNDED_SIDE) return false;
    for (auto h = shape.holes_begin(); h != shape.holes_end(); ++h)
      if (h->bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE) return false;
    return true;
  };
  auto radius = [](const Gt::Site_2& s, const Gt::Point_2& p) {
    return std::sqrt(CGAL::to_double(s.is_point() ? CGAL::squared_distance(s.point(), p) : CGAL::squared_distance(s.segment(), p)));
  };
  // Each Voronoi vertex (a Delaunay face) once: its node, or -1 when it lies outside or on the outline.
  std::unordered_map<const void*, int> node_of;
  auto node = [&](Sdg::Face_handle f) {
    const auto [it, inserted] = node_of.emplace(&*f, -1);
    if (inserted) {
      const Gt::Point_2 p = sdg.primal(f);
      const double r = radius(f->vertex(0)->site(), p);
      if (r > 1e-6 && inside(p)) {
        it->second = int(g.pos.size());
        g.pos.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
        g.time.push_back(r);
      }
    }
    return it->second;
  };
  auto endpoint_of = [](const Gt::Site_2& pt, const Gt::Site_2& seg) {
    return pt.is_point() && seg.is_segment() && (pt.point() == seg.source() || pt.point() == seg.target());
  };
  for (auto e = sdg.finite_edges_begin(); e != sdg.finite_edges_end(); ++e) {
    const Sdg::Face_handle f = e->first, h = f->neighbor(e->second);
    if (sdg.is_infinite(f) || sdg.is_infinite(h)) continue;
    const Gt::Site_2 s1 = f->vertex(Sdg::ccw(e->second))->site(), s2 = f->vertex(Sdg::cw(e->second))->site();
    if (endpoint_of(s1, s2) || endpoint_of(s2, s1)) continue;
    const int a = node(f), b = node(h);
    if (a >= 0 && b >= 0 && a != b) g.edges.push_back({a, b});
  }
  return true;
}

}  // namespace aisketch
