#include "planning/axis_sources.hpp"

#include <CGAL/create_straight_skeleton_from_polygon_with_holes_2.h>

#include <map>

namespace aisketch {

bool add_straight_skeleton_axis(const outlines::PolygonWithHoles& shape, AxisGraph& g) {
  const auto ss = CGAL::create_interior_straight_skeleton_2(shape, outlines::K());
  if (!ss) return false;
  std::map<int, int> node_of;
  auto node = [&](const auto& v) {
    auto [it, inserted] = node_of.emplace(v->id(), int(g.pos.size()));
    if (inserted) {
      g.pos.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()));
      g.time.push_back(CGAL::to_double(v->time()));
    }
    return it->second;
  };
  for (auto h = ss->halfedges_begin(); h != ss->halfedges_end(); ++h) {
    if (!h->is_bisector() || h->id() > h->opposite()->id()) continue;
    const auto a = h->opposite()->vertex(), b = h->vertex();
    if (!a->is_skeleton() || !b->is_skeleton()) continue;  // bisectors into the outline's corners
    g.edges.push_back({node(a), node(b)});
  }
  return true;
}

}  // namespace aisketch
