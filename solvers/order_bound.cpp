#include "solvers/order_bound.hpp"

#include <algorithm>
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

// A stroke's candidate ends as seen by the bound: open strokes their two ends, closed strokes a
// disc around their vertices (any vertex may be the anchor).
struct EndSet {
  Vec2 a, b;                       // open: the two ends; closed: centre (a == b)
  double radius = 0;               // closed: every vertex lies within radius of the centre
  const std::vector<Vec2>* loop = nullptr;  // closed: the vertices, for exact distances when few
};

EndSet end_set(const Stroke& s) {
  if (!s.closed) return {s.points.front(), s.points.back(), 0.0, nullptr};
  Vec2 c(0, 0);
  for (const Vec2& p : s.points) c += p;
  c /= double(s.points.size());
  double r = 0;
  for (const Vec2& p : s.points) r = std::max(r, (p - c).norm());
  return {c, c, r, &s.points};
}

double gap(const EndSet& s, const EndSet& t) {
  const std::size_t ns = s.loop ? s.loop->size() : 2, nt = t.loop ? t.loop->size() : 2;
  if ((s.loop || t.loop) && ns * nt <= 64) {  // exact closest pair
    auto ends = [](const EndSet& e) { return e.loop ? *e.loop : std::vector<Vec2>{e.a, e.b}; };
    const auto ps = ends(s), pt = ends(t);
    double d = std::numeric_limits<double>::infinity();
    for (const Vec2& p : ps)
      for (const Vec2& q : pt) d = std::min(d, (p - q).norm());
    return d;
  }
  const double d = std::min({(s.a - t.a).norm(), (s.a - t.b).norm(), (s.b - t.a).norm(), (s.b - t.b).norm()});
  return std::max(0.0, d - s.radius - t.radius);
}

// Minimum spanning tree of nodes 1..n under w(i,j) + π_i + π_j (dense Prim); fills degree.
double prim(const std::vector<float>& w, std::size_t n, const std::vector<double>& pi, std::vector<int>& degree) {
  std::vector<double> key(n + 1, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n + 1, -1);
  std::vector<char> in(n + 1, 0);
  double total = 0;
  key[1] = 0;
  for (std::size_t it = 0; it < n; ++it) {
    std::size_t u = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t v = 1; v <= n; ++v)
      if (!in[v] && key[v] < best) { best = key[v]; u = v; }
    in[u] = 1;
    total += best;
    if (parent[u] > 0) { ++degree[u]; ++degree[std::size_t(parent[u])]; }
    const float* row = &w[(u - 1) * n];
    for (std::size_t v = 1; v <= n; ++v) {
      if (in[v]) continue;
      const double c = row[v - 1] + pi[u] + pi[v];
      if (c < key[v]) { key[v] = c; parent[v] = int(u); }
    }
  }
  return total;
}

OrderBound held_karp(const std::vector<EndSet>& ends, const std::vector<double>& home_w, const MoveCost& cost, const BoundOptions& o) {
  const std::size_t n = ends.size();
  std::vector<float> w(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) w[i * n + j] = float(i == j ? 0.0 : cost.lower_bound(gap(ends[i], ends[j])));
  // float rounding must not lift the bound: shave a relative epsilon off every weight.
  for (float& x : w) x = std::nextafter(x * (1.0f - 1e-6f), 0.0f);
  std::vector<double> pi(n + 1, 0.0);
  OrderBound best{0.0, "held-karp-1tree", 0};
  const auto deadline = Clock::now() + std::chrono::microseconds(long(o.time_limit_ms * 1000));
  double lambda = 2.0;
  int since_better = 0;
  for (int it = 0; it < o.max_iterations; ++it) {
    std::vector<int> degree(n + 1, 0);
    double tree = prim(w, n, pi, degree);
    // The two cheapest edges from home (node 0, π_0 = 0).
    std::size_t h1 = 0, h2 = 0;
    double c1 = std::numeric_limits<double>::infinity(), c2 = c1;
    for (std::size_t v = 1; v <= n; ++v) {
      const double c = home_w[v - 1] + pi[v];
      if (c < c1) { c2 = c1; h2 = h1; c1 = c; h1 = v; }
      else if (c < c2) { c2 = c; h2 = v; }
    }
    tree += c1 + c2;
    ++degree[h1];
    ++degree[h2];
    const double value = tree - 2.0 * std::accumulate(pi.begin() + 1, pi.end(), 0.0);
    best.iterations = it + 1;
    if (value > best.value + 1e-12) { best.value = value; since_better = 0; }
    else if (++since_better >= 10) { lambda /= 2; since_better = 0; }
    double norm = 0;
    for (std::size_t v = 1; v <= n; ++v) norm += double(degree[v] - 2) * (degree[v] - 2);
    if (norm == 0 || lambda < 1e-6 || Clock::now() > deadline) break;
    const double target = o.upper_bound > 0 ? o.upper_bound : 1.05 * best.value + 1e-9;
    const double step = lambda * std::max(target - value, 1e-9 * (1 + std::abs(value))) / norm;
    for (std::size_t v = 1; v <= n; ++v) pi[v] += step * (degree[v] - 2);
  }
  return best;
}

OrderBound delaunay_one_tree(const std::vector<Stroke>& strokes, const std::vector<std::size_t>& ids, const std::vector<double>& home_w,
                             const MoveCost& cost) {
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
  using SortTraits = CGAL::Spatial_sort_traits_adapter_2<K, CGAL::First_of_pair_property_map<std::pair<K::Point_2, int>>>;
  CGAL::spatial_sort(pts.begin(), pts.end(), SortTraits());
  DT dt;
  DT::Vertex_handle hint;
  struct Edge { double w; std::size_t a, b; };
  std::vector<Edge> edges;
  for (const auto& [p, k] : pts) {
    const std::size_t before = dt.number_of_vertices();
    DT::Vertex_handle v = dt.insert(p, hint == DT::Vertex_handle() ? DT::Face_handle() : hint->face());
    if (dt.number_of_vertices() == before) edges.push_back({0.0, std::size_t(v->info()), std::size_t(k)});  // coincident ends
    else v->info() = k;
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

OrderBound order_lower_bound(const std::vector<Stroke>& strokes, const Vec2& home, const MoveCost& cost, const BoundOptions& options) {
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (!strokes[i].points.empty()) ids.push_back(i);
  if (ids.empty()) return {0.0, "trivial", 0};
  std::vector<EndSet> ends;
  std::vector<double> home_w;
  for (std::size_t k : ids) {
    const Stroke& s = strokes[k];
    double d = std::numeric_limits<double>::infinity();
    if (s.closed) for (const Vec2& p : s.points) d = std::min(d, (p - home).norm());
    else d = std::min((s.points.front() - home).norm(), (s.points.back() - home).norm());
    home_w.push_back(cost.lower_bound(d));
    ends.push_back(end_set(s));
  }
  if (ids.size() == 1) return {2.0 * home_w[0], "trivial", 0};
  const OrderBound plain = delaunay_one_tree(strokes, ids, home_w, cost);
  if (ids.size() > options.dense_limit) return plain;
  OrderBound hk = held_karp(ends, home_w, cost, options);
  return hk.value >= plain.value ? hk : plain;  // both are valid; keep the stronger
}

}  // namespace aisketch
