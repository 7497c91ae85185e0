#include "solvers/greedy_edge_order.hpp"

#include <algorithm>
#include <numeric>

#include "solvers/point_index.hpp"

namespace aisketch {

namespace {

// Union–find over the strokes, so that no link closes a loop of fragments.
struct Fragments {
  std::vector<std::size_t> parent;
  explicit Fragments(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  bool join(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[a] = b;
    return true;
  }
};

}  // namespace

std::vector<PlanStep> greedy_edge_steps(const std::vector<Stroke>& strokes, const Vec2& home, int neighbours) {
  // Nodes: home and every non-empty stroke, each with two ends (2k: its start, 2k+1: its finish); a
  // closed stroke's and home's two ends are the same point.
  std::vector<std::size_t> stroke_of = {0};  // node → stroke index (node 0 is home)
  std::vector<Vec2> ends = {home, home};
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& s = strokes[i];
    if (s.points.empty()) continue;
    stroke_of.push_back(i);
    ends.push_back(s.points.front());
    ends.push_back(s.closed ? s.points.front() : s.points.back());
  }
  const std::size_t nodes = stroke_of.size();
  if (nodes == 1) return {};

  struct Link {
    double length;
    int a, b;  // ends
  };
  std::vector<Link> links;
  {
    PointIndex index(ends);
    for (std::size_t p = 0; p < ends.size(); ++p)
      for (int q : index.k_nearest(ends[p], neighbours + 2))
        if (std::size_t(q) / 2 != p / 2 && std::size_t(q) > p)
          links.push_back({(ends[p] - ends[std::size_t(q)]).norm(), int(p), q});
  }
  std::sort(links.begin(), links.end(), [](const Link& x, const Link& y) {
    return x.length < y.length || (x.length == y.length && (x.a < y.a || (x.a == y.a && x.b < y.b)));
  });
  std::vector<int> partner(ends.size(), -1);  // the end each end is linked to
  Fragments fragments(nodes);
  std::size_t linked = 0;
  for (const Link& l : links) {
    if (linked + 1 >= nodes) break;  // one fragment left: closing it is the last link
    if (partner[std::size_t(l.a)] >= 0 || partner[std::size_t(l.b)] >= 0) continue;
    if (!fragments.join(std::size_t(l.a) / 2, std::size_t(l.b) / 2)) continue;
    partner[std::size_t(l.a)] = l.b;
    partner[std::size_t(l.b)] = l.a;
    ++linked;
  }

  // The fragments' free ends, chained nearest first from home's fragment: walk a fragment to its
  // other free end, then jump to the nearest free end of a fragment not yet visited.
  std::vector<int> free_ends;
  for (std::size_t p = 0; p < ends.size(); ++p)
    if (partner[p] < 0) free_ends.push_back(int(p));
  std::vector<int> far_end(ends.size(), -1);  // free end → the free end at its fragment's other side
  for (int f : free_ends) {
    if (far_end[std::size_t(f)] >= 0) continue;
    int p = f;
    for (;;) {
      const int q = p ^ 1;  // across the node
      if (partner[std::size_t(q)] < 0) break;
      p = partner[std::size_t(q)];
    }
    far_end[std::size_t(f)] = p ^ 1;
    far_end[std::size_t(p ^ 1)] = f;
  }
  std::vector<Vec2> free_points;
  for (int f : free_ends) free_points.push_back(ends[std::size_t(f)]);
  PointIndex open(free_points);
  std::vector<int> slot(ends.size(), -1);
  for (std::size_t k = 0; k < free_ends.size(); ++k) slot[std::size_t(free_ends[k])] = int(k);

  // The walk: enter a node at end p, leave through the other, follow the link; stop at a free end or
  // at home. Every stroke passed is a step, reversed when entered at its finish.
  std::vector<PlanStep> steps;
  steps.reserve(nodes - 1);
  auto walk = [&](int p) {
    for (;;) {
      const std::size_t node = std::size_t(p) / 2;
      if (node == 0) return p;
      steps.push_back({stroke_of[node], (p & 1) != 0, 0});
      const int q = p ^ 1;
      if (partner[std::size_t(q)] < 0) return q;
      p = partner[std::size_t(q)];
    }
  };
  // Home's fragment: out through home's end 1 to its free end A first; the side beyond home's end 0,
  // entered at its free end B, last, back into home. Links never close a loop, so both exist.
  const int a = partner[1] < 0 ? 1 : walk(partner[1]);
  const int b = far_end[std::size_t(a)];  // the fragment's other free end: 0 when home's end 0 is free
  open.remove(slot[std::size_t(a)]);
  open.remove(slot[std::size_t(b)]);
  int exit_end = a;
  while (open.size() > 0) {
    const int k = open.nearest(ends[std::size_t(exit_end)]);
    const int f = free_ends[std::size_t(k)];
    open.remove(k);
    open.remove(slot[std::size_t(far_end[std::size_t(f)])]);
    exit_end = walk(f);
  }
  if (b != 0) walk(b);
  return steps;
}

}  // namespace aisketch
