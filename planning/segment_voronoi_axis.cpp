#include "planning/axis_sources.hpp"

#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "planning/disjoint_sets.hpp"

namespace aisketch {

namespace {

// The axis of one shape in a canonical form, appended to `g`. CGAL resolves cocircular sites (common
// on pixel outlines) in an order that follows heap addresses, so the same shape can give different
// triangulations from run to run: coincident Voronoi vertices joined by zero-length edges, numbered
// differently. Merging the vertices that coincide (within 1e-7 px), numbering them by position and
// sorting the edges makes the axis, and every stroke drawn from it, the same on every run.
void append_canonical(const AxisGraph& local, AxisGraph& g) {
  const std::size_t n = local.pos.size();
  constexpr double kSame = 1e-7;
  std::vector<std::size_t> by_x(n);
  std::iota(by_x.begin(), by_x.end(), std::size_t(0));
  const auto before = [&](std::size_t i, std::size_t j) {
    return local.pos[i].x < local.pos[j].x || (local.pos[i].x == local.pos[j].x && local.pos[i].y < local.pos[j].y);
  };
  std::sort(by_x.begin(), by_x.end(), before);
  DisjointSets same(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n && local.pos[by_x[j]].x - local.pos[by_x[i]].x < kSame; ++j)
      if (std::abs(local.pos[by_x[j]].y - local.pos[by_x[i]].y) < kSame) same.join(by_x[i], by_x[j]);
  // Each cluster is represented by its first member in position order; clusters are numbered in that order.
  std::vector<int> index(n, -1), cluster_index(n, -1);
  const int base = int(g.pos.size());
  for (const std::size_t v : by_x) {
    const std::size_t root = same.find(v);
    if (cluster_index[root] < 0) {
      cluster_index[root] = int(g.pos.size()) - base;
      g.pos.push_back(local.pos[v]);
      g.time.push_back(local.time[v]);
    } else {
      double& t = g.time[std::size_t(base + cluster_index[root])];
      t = std::min(t, local.time[v]);
    }
    index[v] = base + cluster_index[root];
  }
  std::vector<std::pair<int, int>> edges;
  for (const auto& e : local.edges) {
    const int a = index[std::size_t(e.a)], b = index[std::size_t(e.b)];
    if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(edges.begin(), edges.end());
  for (const auto& [a, b] : edges) g.edges.push_back({a, b});
}

}  // namespace

// Edges between a segment and its own endpoint (the perpendiculars from reflex corners) and edges that
// reach the outline (radius 0, at convex corners) are not part of the medial axis; parabolic arcs
// become straight edges between their Voronoi vertices (the outline's vertices are about a pixel apart).
bool add_segment_voronoi_axis(const outlines::PolygonWithHoles& shape, AxisGraph& out) {
  using Gt =
      CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<outlines::K, CGAL::Field_with_sqrt_tag>;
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
  AxisGraph g;

  auto inside = [&](const Gt::Point_2& p) {
    if (shape.outer_boundary().bounded_side(p) != CGAL::ON_BOUNDED_SIDE) return false;
    for (auto h = shape.holes_begin(); h != shape.holes_end(); ++h)
      if (h->bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE) return false;
    return true;
  };
  auto radius = [](const Gt::Site_2& s, const Gt::Point_2& p) {
    return std::sqrt(
        CGAL::to_double(s.is_point() ? CGAL::squared_distance(s.point(), p) : CGAL::squared_distance(s.segment(), p)));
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
  append_canonical(g, out);
  return true;
}

}  // namespace aisketch
