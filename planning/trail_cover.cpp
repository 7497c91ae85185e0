#include "planning/trail_cover.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/disjoint_sets.hpp"

namespace aisketch {

namespace {

struct Adjacent {
  int edge;   // index into the edge list (virtual edges follow the real ones)
  int other;  // node at the far end
};

// Direction in which an edge leaves a node, from a point a little way along it.
Vec2 leaving(const StrokeGraph::Edge& e, bool from_a) {
  const auto& p = e.points;
  const std::size_t k = std::min<std::size_t>(3, p.size() - 1);
  const Vec2 d = from_a ? Vec2(p[k] - p[0]) : Vec2(p[p.size() - 1 - k] - p.back());
  const double n = d.norm();
  return n > 1e-12 ? Vec2(d / n) : Vec2(0, 0);
}

}  // namespace

std::size_t trail_floor(const StrokeGraph& g) {
  DisjointSets comp(g.nodes.size());
  std::vector<int> degree(g.nodes.size(), 0);
  for (const auto& e : g.edges) {
    ++degree[std::size_t(e.a)];
    ++degree[std::size_t(e.b)];
    comp.join(std::size_t(e.a), std::size_t(e.b));
  }
  std::vector<std::size_t> odd(g.nodes.size(), 0);
  std::vector<char> has_edges(g.nodes.size(), 0);
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    if (degree[v] == 0) continue;
    has_edges[comp.find(v)] = 1;
    if (degree[v] % 2) ++odd[comp.find(v)];
  }
  std::size_t total = 0;
  for (std::size_t r = 0; r < g.nodes.size(); ++r)
    if (has_edges[r]) total += std::max<std::size_t>(1, odd[r] / 2);
  return total;
}

namespace {

// The graph with the odd nodes of each component paired, nearest first, by virtual edges: every node
// even, so each component has an Euler circuit. Virtual edges are numbered after the m real ones.
struct EvenGraph {
  const StrokeGraph& g;
  std::size_t m = 0;
  std::vector<std::vector<Adjacent>> adj;
  std::vector<std::pair<int, int>> virtual_edges;
  bool is_virtual(int edge) const { return std::size_t(edge) >= m; }
  std::size_t edge_count() const { return m + virtual_edges.size(); }
};

EvenGraph pair_odd_nodes(const StrokeGraph& g) {
  const std::size_t n = g.nodes.size(), m = g.edges.size();
  EvenGraph eg{g, m, std::vector<std::vector<Adjacent>>(n), {}};
  for (std::size_t i = 0; i < m; ++i) {
    eg.adj[std::size_t(g.edges[i].a)].push_back({int(i), g.edges[i].b});
    eg.adj[std::size_t(g.edges[i].b)].push_back({int(i), g.edges[i].a});
  }
  DisjointSets comp(n);
  for (const auto& e : g.edges) comp.join(std::size_t(e.a), std::size_t(e.b));
  std::vector<std::vector<int>> odd_by_comp(n);
  for (std::size_t v = 0; v < n; ++v)
    if (eg.adj[v].size() % 2) odd_by_comp[comp.find(v)].push_back(int(v));
  for (auto& odd : odd_by_comp) {
    std::vector<char> used(odd.size(), 0);
    for (std::size_t i = 0; i < odd.size(); ++i) {
      if (used[i]) continue;
      used[i] = 1;
      std::size_t best = i;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < odd.size(); ++j)
        if (!used[j]) {
          const double d = (g.nodes[std::size_t(odd[i])] - g.nodes[std::size_t(odd[j])]).squaredNorm();
          if (d < best_d) {
            best_d = d;
            best = j;
          }
        }
      used[best] = 1;
      const int id = int(m + eg.virtual_edges.size());
      eg.virtual_edges.emplace_back(odd[i], odd[best]);
      eg.adj[std::size_t(odd[i])].push_back({id, odd[best]});
      eg.adj[std::size_t(odd[best])].push_back({id, odd[i]});
    }
  }
  return eg;
}

struct CircuitStep {
  int node, edge;  // the node reached and the edge that reached it (−1 for the start)
  bool forward;    // a real edge walked from its a to its b
};

// Walks the circuit of the component containing `start` (Hierholzer with a stack), choosing at every
// node the unused edge that turns least; marks the edges it walks in `used`. path[0] is the start.
std::vector<CircuitStep> walk_circuit(const EvenGraph& eg, int start, std::vector<char>& used) {
  const StrokeGraph& g = eg.g;
  std::vector<CircuitStep> stack{{start, -1, true}}, path;
  while (!stack.empty()) {
    CircuitStep& top = stack.back();
    const int v = top.node;
    Vec2 arriving(0, 0);
    if (top.edge >= 0 && !eg.is_virtual(top.edge)) arriving = -leaving(g.edges[std::size_t(top.edge)], !top.forward);
    int pick = -1;
    double best = -2.0;
    for (const Adjacent& a : eg.adj[std::size_t(v)]) {
      if (used[std::size_t(a.edge)]) continue;
      double straight = -1.5;  // virtual edges only when nothing real is left here
      if (!eg.is_virtual(a.edge)) {
        const auto& e = g.edges[std::size_t(a.edge)];
        straight = arriving.dot(leaving(e, e.a == v));
      }
      if (straight > best) {
        best = straight;
        pick = a.edge;
      }
    }
    if (pick < 0) {
      path.push_back(top);
      stack.pop_back();
      continue;
    }
    used[std::size_t(pick)] = 1;
    int other;
    bool forward = true;
    if (!eg.is_virtual(pick)) {
      const auto& e = g.edges[std::size_t(pick)];
      forward = e.a == v;
      other = forward ? e.b : e.a;
    } else {
      const auto& ve = eg.virtual_edges[std::size_t(pick) - eg.m];
      other = ve.first == v ? ve.second : ve.first;
    }
    stack.push_back({other, pick, forward});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// Cuts a circuit at its virtual edges into trails (one stroke each), rotated so that it begins right
// after a virtual edge when it has one; a circuit without one that returns to its start is closed.
void append_trails(const EvenGraph& eg, const std::vector<CircuitStep>& path, std::vector<Stroke>& out) {
  std::size_t first = 1;
  for (std::size_t k = 1; k < path.size(); ++k)
    if (eg.is_virtual(path[k].edge)) {
      first = k + 1;
      break;
    }
  Stroke current;
  auto flush = [&](bool closed) {
    if (current.points.size() >= 2) {
      current.closed = closed && current.points.size() >= 3;
      if (current.closed) current.points.pop_back();
      out.push_back(current);
    }
    current = Stroke{};
  };
  bool any_virtual = false;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const CircuitStep& step = path[1 + (first - 1 + k) % (path.size() - 1)];
    if (eg.is_virtual(step.edge)) {
      any_virtual = true;
      flush(false);
      continue;
    }
    const auto& pts = eg.g.edges[std::size_t(step.edge)].points;
    if (step.forward)
      current.points.insert(current.points.end(), pts.begin() + (current.points.empty() ? 0 : 1), pts.end());
    else
      current.points.insert(current.points.end(), pts.rbegin() + (current.points.empty() ? 0 : 1), pts.rend());
  }
  const bool loop =
      !any_virtual && !current.points.empty() && (current.points.front() - current.points.back()).norm() < 1e-9;
  flush(loop);
}

}  // namespace

std::vector<Stroke> cover_with_trails(const StrokeGraph& g) {
  const EvenGraph eg = pair_odd_nodes(g);
  std::vector<char> used(eg.edge_count(), 0);
  std::vector<Stroke> out;
  for (std::size_t v = 0; v < g.nodes.size(); ++v) {
    // Start where an odd node is (or anywhere), so a virtual edge splits the circuit into trails.
    if (std::all_of(eg.adj[v].begin(), eg.adj[v].end(), [&](const Adjacent& a) { return used[std::size_t(a.edge)]; }))
      continue;
    append_trails(eg, walk_circuit(eg, int(v), used), out);
  }
  return out;
}

}  // namespace aisketch
