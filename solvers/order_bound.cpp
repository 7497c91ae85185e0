#include "solvers/order_bound.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

namespace aisketch {

namespace {

using Clock = std::chrono::steady_clock;

// The pen's entries and exits as nodes: an open stroke gives two (its ends, joined by the stroke,
// which every tour draws), a closed stroke one (entered and left at the same vertex, any of them).
struct EndNode {
  std::size_t stroke = 0;        // index into the stroke list the bound was given
  bool forced = false;           // an open stroke's end: one of its two tour edges is the stroke
  std::vector<Vec2> candidates;  // open: the end; closed: every vertex
};

// Exact cost between two nodes: the cheapest pair of their candidates, visited by distance and cut off
// where the distance-only bound already reaches the best found (it grows with distance).
double node_cost(const EndNode& x, const EndNode& y, const MoveCost& cost) {
  if (x.candidates.size() == 1 && y.candidates.size() == 1) return cost(x.candidates[0], y.candidates[0]);
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> pairs;
  pairs.reserve(x.candidates.size() * y.candidates.size());
  for (std::size_t i = 0; i < x.candidates.size(); ++i)
    for (std::size_t j = 0; j < y.candidates.size(); ++j)
      pairs.push_back({(x.candidates[i] - y.candidates[j]).norm(), {i, j}});
  std::sort(pairs.begin(), pairs.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [d, ij] : pairs) {
    if (cost.lower_bound(d) >= best) break;
    best = std::min(best, cost(x.candidates[ij.first], y.candidates[ij.second]));
  }
  return best;
}

// A node's candidates as a disc: its centre and the radius that holds them all.
struct Disc {
  Vec2 centre{0, 0};
  double radius = 0;
};

Disc disc_of(const EndNode& x) {
  Vec2 c(0, 0);
  for (const Vec2& p : x.candidates) c += p;
  c /= double(x.candidates.size());
  double r = 0;
  for (const Vec2& p : x.candidates) r = std::max(r, (p - c).norm());
  return {c, r};
}

// The closest distance between two nodes' candidates, exact where they are few, else a lower bound
// of it from their discs (enough for the distance-only weights, which it keeps valid, and for
// choosing each node's nearest).
double closest(const EndNode& x, const Disc& dx, const EndNode& y, const Disc& dy) {
  if (x.candidates.size() * y.candidates.size() > 64)
    return std::max(0.0, (dx.centre - dy.centre).norm() - dx.radius - dy.radius);
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& p : x.candidates)
    for (const Vec2& q : y.candidates) d = std::min(d, (p - q).norm());
  return d;
}

// The 1-tree's weights between end nodes (m × m, float) and from home: the distance-only bound
// everywhere, the exact cost to each node's nearest (all pairs up to exact_all_up_to nodes).
struct EndWeights {
  std::vector<float> w;
  std::vector<double> home_w;
};

EndWeights end_weights(const std::vector<EndNode>& nodes, const Vec2& home, const MoveCost& cost,
                       const BoundOptions& o) {
  const std::size_t m = nodes.size();
  std::vector<float> w(m * m, 0.0f);
  std::vector<float> dist(m * m, 0.0f);
  std::vector<Disc> discs;
  for (const EndNode& x : nodes) discs.push_back(disc_of(x));
  for (std::size_t x = 0; x < m; ++x)
    for (std::size_t y = x + 1; y < m; ++y)
      dist[x * m + y] = dist[y * m + x] = float(closest(nodes[x], discs[x], nodes[y], discs[y]) * (1.0 - 1e-6));
  std::vector<char> exact(m * m, 0);
  const std::size_t k_near = std::min<std::size_t>(m - 1, m <= o.exact_all_up_to ? m - 1 : o.exact_neighbours);
  std::vector<std::size_t> order(m);
  for (std::size_t x = 0; x < m; ++x) {
    std::iota(order.begin(), order.end(), 0);
    if (k_near < m - 1) {
      std::nth_element(order.begin(), order.begin() + long(k_near), order.end(),
                       [&](std::size_t a, std::size_t b) { return dist[x * m + a] < dist[x * m + b]; });
    }
    for (std::size_t r = 0; r <= std::min(k_near, m - 1); ++r) {
      const std::size_t y = order[r];
      if (y != x) exact[x * m + y] = exact[y * m + x] = 1;
    }
  }
  for (std::size_t x = 0; x < m; ++x) {
    for (std::size_t y = x + 1; y < m; ++y) {
      if (nodes[x].stroke == nodes[y].stroke) continue;
      // The cost itself where it is cheap to find (large loops on both sides: their distance-only bound).
      const bool cheap = nodes[x].candidates.size() * nodes[y].candidates.size() <= 4096;
      const double c =
          exact[x * m + y] && cheap ? node_cost(nodes[x], nodes[y], cost) : cost.lower_bound(dist[x * m + y]);
      // float rounding must not lift the bound: shave a relative epsilon off every weight.
      w[x * m + y] = w[y * m + x] = std::nextafter(float(c) * (1.0f - 1e-6f), 0.0f);
    }
  }
  std::vector<double> home_w(m);
  for (std::size_t x = 0; x < m; ++x) {
    double c = std::numeric_limits<double>::infinity();
    for (const Vec2& p : nodes[x].candidates) c = std::min(c, cost(home, p));
    home_w[x] = c * (1.0 - 1e-9);
  }

  return {std::move(w), std::move(home_w)};
}

// Work space of stroke_tree, for n strokes.
struct TreeScratch {
  explicit TreeScratch(std::size_t n) : key(n), link(n), in(n) {}
  std::vector<double> key;
  std::vector<std::array<int, 2>> link;  // the tree link's (in-tree node, this stroke's node)
  std::vector<char> in;
};

// Prim's minimum spanning tree of the strokes, each link at the cheapest pair of their end nodes under
// the penalized weights w(x, y) + π(x) + π(y); its weight, with each node's tree degree in degree.
double stroke_tree(const std::vector<float>& w, std::size_t m, const std::vector<std::array<int, 2>>& of_stroke,
                   const std::vector<double>& pi, TreeScratch& t, std::vector<int>& degree) {
  const std::size_t n = of_stroke.size();
  std::fill(t.key.begin(), t.key.end(), std::numeric_limits<double>::infinity());
  std::fill(t.in.begin(), t.in.end(), 0);
  std::fill(degree.begin(), degree.end(), 0);
  double value = 0;
  t.key[0] = 0;
  t.link[0] = {-1, -1};
  for (std::size_t step = 0; step < n; ++step) {
    std::size_t u = 0;
    double b = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < n; ++v)
      if (!t.in[v] && t.key[v] < b) {
        b = t.key[v];
        u = v;
      }
    t.in[u] = 1;
    value += b;
    if (t.link[u][0] >= 0) {
      ++degree[std::size_t(t.link[u][0])];
      ++degree[std::size_t(t.link[u][1])];
    }
    for (int xi : of_stroke[u]) {
      if (xi < 0) continue;
      const std::size_t x = std::size_t(xi);
      const float* row = &w[x * m];
      for (std::size_t v = 0; v < n; ++v) {
        if (t.in[v]) continue;
        for (int yi : of_stroke[v]) {
          if (yi < 0) continue;
          const double c = row[yi] + pi[x] + pi[std::size_t(yi)];
          if (c < t.key[v]) {
            t.key[v] = c;
            t.link[v] = {xi, yi};
          }
        }
      }
    }
  }
  return value;
}

// Held–Karp 1-tree bound over the end nodes, with the strokes as forced edges: a tour minus home is a
// spanning tree of the ends that holds every stroke, so the minimum such tree (a spanning tree of the
// strokes, each link at the cheapest pair of their ends) plus home's two cheapest links bounds it,
// and node penalties π (subgradient ascent towards every end having one pen-up link, closed strokes
// two) tighten it. Weights are the move cost itself between each node and its exact_neighbours
// nearest, and the distance-only bound beyond.
OrderBound held_karp_ends(const std::vector<Stroke>& strokes, const std::vector<std::size_t>& ids, const Vec2& home,
                          const MoveCost& cost_in, const BoundOptions& o) {
  std::vector<EndNode> nodes;
  std::vector<std::array<int, 2>> of_stroke;  // node indices per stroke (second −1 for closed)
  std::vector<Vec2> all_points;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const Stroke& s = strokes[ids[k]];
    if (s.closed) {
      of_stroke.push_back({int(nodes.size()), -1});
      nodes.push_back({k, false, s.points});
    } else {
      of_stroke.push_back({int(nodes.size()), int(nodes.size()) + 1});
      nodes.push_back({k, true, {s.points.front()}});
      nodes.push_back({k, true, {s.points.back()}});
    }
  }
  for (const EndNode& x : nodes) all_points.insert(all_points.end(), x.candidates.begin(), x.candidates.end());
  all_points.push_back(home);
  const std::unique_ptr<MoveCost> fast = cost_in.prepared(all_points);
  const MoveCost& cost = fast ? *fast : cost_in;
  const std::size_t m = nodes.size(), n = ids.size();

  const EndWeights weights = end_weights(nodes, home, cost, o);
  const std::vector<float>& w = weights.w;
  const std::vector<double>& home_w = weights.home_w;

  std::vector<double> pi(m, 0.0);
  OrderBound best{0.0, "held-karp-ends", 0};
  const auto deadline = Clock::now() + std::chrono::microseconds(long(o.time_limit_ms * 1000));
  double lambda = 2.0;
  int since_better = 0;
  TreeScratch scratch(n);
  std::vector<int> degree(m);
  for (int it = 0; it < o.max_iterations; ++it) {
    double value = stroke_tree(w, m, of_stroke, pi, scratch, degree);
    // Home's two cheapest links, to two different nodes.
    std::size_t h1 = 0, h2 = 0;
    double c1 = std::numeric_limits<double>::infinity(), c2 = c1;
    for (std::size_t x = 0; x < m; ++x) {
      const double c = home_w[x] + pi[x];
      if (c < c1) {
        c2 = c1;
        h2 = h1;
        c1 = c;
        h1 = x;
      } else if (c < c2) {
        c2 = c;
        h2 = x;
      }
    }
    value += c1 + c2;
    ++degree[h1];
    ++degree[h2];
    double pi_sum = 0;
    for (std::size_t x = 0; x < m; ++x) {
      pi_sum += pi[x];
      if (nodes[x].forced) value += pi[x];  // the stroke's own edge, in every tree
    }
    value -= 2.0 * pi_sum;
    best.iterations = it + 1;
    if (value > best.value + 1e-12) {
      best.value = value;
      since_better = 0;
    } else if (++since_better >= 10) {
      lambda /= 2;
      since_better = 0;
    }
    double norm = 0;
    for (std::size_t x = 0; x < m; ++x) {
      const int g = degree[x] + (nodes[x].forced ? 1 : 0) - 2;
      norm += double(g) * g;
    }
    if (norm == 0 || lambda < 1e-6 || Clock::now() > deadline) break;
    const double target = o.upper_bound > 0 ? o.upper_bound : 1.05 * best.value + 1e-9;
    const double step = lambda * std::max(target - value, 1e-9 * (1 + std::abs(value))) / norm;
    for (std::size_t x = 0; x < m; ++x) pi[x] += step * (degree[x] + (nodes[x].forced ? 1 : 0) - 2);
  }
  return best;
}

OrderBound delaunay_one_tree(const std::vector<Stroke>& strokes, const std::vector<std::size_t>& ids,
                             const std::vector<double>& home_w, const MoveCost& cost) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using DT = CGAL::Delaunay_triangulation_2<K, Tds>;
  const std::size_t n = ids.size();
  std::vector<std::size_t> uf(n);
  std::iota(uf.begin(), uf.end(), 0);
  auto find = [&](std::size_t x) {
    while (uf[x] != x) x = uf[x] = uf[uf[x]];
    return x;
  };
  std::vector<std::pair<K::Point_2, int>> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const Stroke& s = strokes[ids[k]];
    if (s.closed) {
      for (const Vec2& p : s.points) pts.emplace_back(K::Point_2(p.x(), p.y()), int(k));
    } else {
      pts.emplace_back(K::Point_2(s.points.front().x(), s.points.front().y()), int(k));
      pts.emplace_back(K::Point_2(s.points.back().x(), s.points.back().y()), int(k));
    }
  }
  using SortTraits =
      CGAL::Spatial_sort_traits_adapter_2<K, CGAL::First_of_pair_property_map<std::pair<K::Point_2, int>>>;
  CGAL::spatial_sort(pts.begin(), pts.end(), SortTraits());
  DT dt;
  DT::Vertex_handle hint;
  struct Edge {
    double w;
    std::size_t a, b;
  };
  std::vector<Edge> edges;
  for (const auto& [p, k] : pts) {
    const std::size_t before = dt.number_of_vertices();
    DT::Vertex_handle v = dt.insert(p, hint == DT::Vertex_handle() ? DT::Face_handle() : hint->face());
    if (dt.number_of_vertices() == before)
      edges.push_back({0.0, std::size_t(v->info()), std::size_t(k)});  // coincident ends
    else
      v->info() = k;
    hint = v;
  }
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto va = e->first->vertex(DT::cw(e->second)), vb = e->first->vertex(DT::ccw(e->second));
    if (va->info() == vb->info()) continue;
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(va->point(), vb->point())));
    edges.push_back({cost.lower_bound(d), std::size_t(va->info()), std::size_t(vb->info())});
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.w < b.w; });
  double tree = 0;
  for (const Edge& e : edges) {
    const std::size_t ra = find(e.a), rb = find(e.b);
    if (ra == rb) continue;
    uf[ra] = rb;
    tree += e.w;
  }
  std::vector<double> h = home_w;
  std::nth_element(h.begin(), h.begin() + 1, h.end());
  return {tree + h[0] + h[1], "1tree-delaunay", 1};
}

}  // namespace

OrderBound order_lower_bound(const std::vector<Stroke>& strokes, const Vec2& home, const MoveCost& cost,
                             const BoundOptions& options) {
  std::vector<std::size_t> ids;
  std::size_t ends = 0;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (strokes[i].points.empty()) continue;
    ids.push_back(i);
    ends += strokes[i].closed ? 1 : 2;
  }
  if (ids.empty()) return {0.0, "trivial", 0};
  std::vector<double> home_w;
  for (std::size_t k : ids) {
    const Stroke& s = strokes[k];
    double d = std::numeric_limits<double>::infinity();
    if (s.closed)
      for (const Vec2& p : s.points) d = std::min(d, (p - home).norm());
    else
      d = std::min((s.points.front() - home).norm(), (s.points.back() - home).norm());
    home_w.push_back(cost.lower_bound(d));
  }
  if (ids.size() == 1) {  // exact: out to the stroke and back, at its best end or start vertex
    const Stroke& s = strokes[ids[0]];
    double c = std::numeric_limits<double>::infinity();
    if (s.closed)
      for (const Vec2& p : s.points) c = std::min(c, cost(home, p) + cost(p, home));
    else
      c = std::min(cost(home, s.points.front()) + cost(s.points.back(), home),
                   cost(home, s.points.back()) + cost(s.points.front(), home));
    return {c * (1.0 - 1e-9), "exact", 0};
  }
  const OrderBound plain = delaunay_one_tree(strokes, ids, home_w, cost);
  if (ends > options.dense_limit) return plain;
  OrderBound hk = held_karp_ends(strokes, ids, home, cost, options);
  return hk.value >= plain.value ? hk : plain;  // both are valid; keep the stronger
}

}  // namespace aisketch
