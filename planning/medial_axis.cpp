#include "planning/medial_axis.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "planning/axis_sources.hpp"
#include "planning/cgal_outlines.hpp"
#include "planning/disjoint_sets.hpp"

namespace aisketch {

namespace {

// Follows a branch from a leaf, edge by edge: visit(edge, node reached) returns false to stop; it stops
// too at a node off the chain (degree ≠ 2) or after max_edges. Returns the last node reached.
template <class Visit>
int follow_branch(const AxisGraph& g, const std::vector<std::vector<int>>& adj, int leaf, std::size_t max_edges,
                  Visit visit) {
  int at = leaf, e = adj[std::size_t(leaf)][0];
  for (std::size_t n = 0; n < max_edges; ++n) {
    at = g.other(e, at);
    if (!visit(e, at) || adj[std::size_t(at)].size() != 2) break;
    e = adj[std::size_t(at)][0] == e ? adj[std::size_t(at)][1] : adj[std::size_t(at)][0];
  }
  return at;
}

// Removes leaf branches shorter than the half-width where they join (end effects of the outline).
int prune_spurs(AxisGraph& g, double factor) {
  int pruned = 0;
  for (int pass = 0; pass < 8; ++pass) {
    const auto adj = g.adjacency();
    std::vector<int> doomed;
    for (std::size_t v = 0; v < adj.size(); ++v) {
      if (adj[v].size() != 1) continue;
      std::vector<int> walk;
      double length = 0;
      const int at = follow_branch(g, adj, int(v), g.edges.size() + 1, [&](int e, int) {
        walk.push_back(e);
        length += g.length(e);
        return true;
      });
      if (adj[std::size_t(at)].size() >= 3 && length < factor * g.time[std::size_t(at)] + 1.0)
        doomed.insert(doomed.end(), walk.begin(), walk.end());
    }
    if (doomed.empty()) break;
    for (const int e : doomed)
      if (g.edges[std::size_t(e)].alive) g.edges[std::size_t(e)].alive = false, ++pruned;
  }
  return pruned;
}

// A tapering tip thinner than a pixel or two has no outline width left, so the skeleton stops short
// of it: each free end runs on while the ink lasts (turning up to 40° a step to follow a curved tip),
// and stops a pen radius short of where the ink ends, so a round-capped line, whose end already sits
// that far in, keeps its end.
int extend_tips(AxisGraph& g, const cv::Mat& ink, double pen_radius, double reach) {
  const auto adj = g.adjacency();
  int extended = 0;
  auto inside = [&](const cv::Point2d& p) {
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    return x >= 0 && y >= 0 && x < ink.cols && y < ink.rows && ink.at<uchar>(y, x) != 0;
  };
  constexpr double kStep = 0.5;
  const double turns[] = {0.0, 0.35, -0.35, 0.7, -0.7};  // radians
  for (std::size_t v = 0; v < adj.size(); ++v) {
    if (adj[v].size() != 1) continue;
    // The direction over the last two pixels or so of the branch.
    cv::Point2d back = g.pos[v];
    follow_branch(g, adj, int(v), 64, [&](int, int at) {
      back = g.pos[std::size_t(at)];
      return cv::norm(back - g.pos[v]) < 2.0;
    });
    const double len = cv::norm(g.pos[v] - back);
    if (len < 1e-9) continue;
    cv::Point2d u = (g.pos[v] - back) / len, p = g.pos[v];
    std::vector<cv::Point2d> path{p};
    for (double run = 0; run + kStep <= reach;) {
      bool moved = false;
      for (const double a : turns) {
        const cv::Point2d w(std::cos(a) * u.x - std::sin(a) * u.y, std::sin(a) * u.x + std::cos(a) * u.y);
        if (!inside(p + kStep * w)) continue;
        p += kStep * w;
        u = 0.5 * (u + w);
        u /= cv::norm(u);
        path.push_back(p);
        run += kStep;
        moved = true;
        break;
      }
      if (!moved) break;
    }
    // Back off a pen radius along the followed path.
    const std::size_t keep =
        path.size() > 1 ? std::size_t(std::max(0.0, double(path.size() - 1) - pen_radius / kStep)) : 0;
    if (keep < 1) continue;
    int last = int(v);
    for (std::size_t k = 2; k <= keep; k += 2) {  // a vertex every pixel
      g.pos.push_back(path[k]);
      g.time.push_back(0.0);
      g.edges.push_back({last, int(g.pos.size()) - 1});
      last = int(g.pos.size()) - 1;
    }
    if (keep % 2 == 1) {
      g.pos.push_back(path[keep]);
      g.time.push_back(0.0);
      g.edges.push_back({last, int(g.pos.size()) - 1});
    }
    ++extended;
  }
  return extended;
}

// Junctions closer than their half-widths merged into one node (a T or an X drawn with a thick brush
// splits into two or more skeleton nodes); the graph of what is left, with merged positions.
AxisGraph merge_close_junctions(AxisGraph& g, int* junctions_merged) {
  DisjointSets merged(g.pos.size());
  auto find = [&](int x) { return int(merged.find(std::size_t(x))); };
  {
    const auto adj = g.adjacency();
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
      auto& edge = g.edges[e];
      if (!edge.alive || adj[std::size_t(edge.a)].size() < 3 || adj[std::size_t(edge.b)].size() < 3) continue;
      if (g.length(int(e)) > 0.5 * (g.time[std::size_t(edge.a)] + g.time[std::size_t(edge.b)])) continue;
      edge.alive = false;
      merged.join(std::size_t(edge.a), std::size_t(edge.b));
      ++*junctions_merged;
    }
  }
  // Merged positions; then chains through degree-2 nodes become the graph's edges.
  std::vector<cv::Point2d> sum(g.pos.size(), {0, 0});
  std::vector<int> count(g.pos.size(), 0);
  for (std::size_t v = 0; v < g.pos.size(); ++v)
    sum[std::size_t(find(int(v)))] += g.pos[v], ++count[std::size_t(find(int(v)))];
  AxisGraph m;
  std::vector<int> id(g.pos.size(), -1);
  for (auto& e : g.edges) {
    if (!e.alive) continue;
    for (int* end : {&e.a, &e.b}) {
      const int r = find(*end);
      if (id[std::size_t(r)] < 0) {
        id[std::size_t(r)] = int(m.pos.size());
        m.pos.push_back(sum[std::size_t(r)] / count[std::size_t(r)]);
        m.time.push_back(g.time[std::size_t(r)]);
      }
    }
    if (find(e.a) != find(e.b)) m.edges.push_back({id[std::size_t(find(e.a))], id[std::size_t(find(e.b))]});
  }
  return m;
}

}  // namespace

MedialAxis medial_axis(const SketchRaster& lines, const MedialAxisOptions& o) {
  MedialAxis out;
  out.leftover = cv::Mat::zeros(lines.ink.size(), CV_8UC1);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(lines.ink, labels, stats, centroids, 8, CV_32S);
  for (int i = 1; i < n; ++i) {
    report_progress(o.progress, std::size_t(i - 1), std::size_t(n - 1));
    ++out.components;
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const cv::Rect roi = (box + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, labels.cols, labels.rows);
    const cv::Mat comp = labels(roi) == i;
    std::vector<outlines::PolygonWithHoles> shapes;
    AxisGraph g;
    bool ok = stats.at<int>(i, cv::CC_STAT_AREA) >= 6 &&
              outlines::component_outlines(comp, {o.outline_simplify_px, o.outline_smooth_px}, shapes);
    for (std::size_t s = 0; s < shapes.size() && ok; ++s) {
      try {
        ok = o.source == MedialAxisSource::segment_voronoi ? add_segment_voronoi_axis(shapes[s], g)
                                                           : add_straight_skeleton_axis(shapes[s], g);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || g.edges.empty()) {
      out.leftover(roi).setTo(255, comp);
      ++out.fallbacks;
      continue;
    }
    out.spurs_pruned += prune_spurs(g, o.spur_factor);

    AxisGraph m = merge_close_junctions(g, &out.junctions_merged);
    if (o.pen_radius_px > 0) out.tips_extended += extend_tips(m, comp, o.pen_radius_px, o.tip_reach_px);
    const auto adj = m.adjacency();
    std::vector<bool> used(m.edges.size(), false);
    std::vector<int> graph_node(m.pos.size(), -1);
    auto to_mm = [&](const cv::Point2d& p) { return lines.px_to_mm(Vec2(p.x + roi.x, p.y + roi.y)); };
    auto gnode = [&](int v) {
      if (graph_node[std::size_t(v)] < 0) {
        graph_node[std::size_t(v)] = int(out.graph.nodes.size());
        out.graph.nodes.push_back(to_mm(m.pos[std::size_t(v)]));
      }
      return graph_node[std::size_t(v)];
    };
    auto walk = [&](int start, int e) {
      std::vector<cv::Point2f> chain{cv::Point2f(m.pos[std::size_t(start)])};
      int at = start;
      for (;;) {
        used[std::size_t(e)] = true;
        at = m.other(e, at);
        chain.emplace_back(m.pos[std::size_t(at)]);
        if (adj[std::size_t(at)].size() != 2 || at == start) break;
        const int next = adj[std::size_t(at)][0] == e ? adj[std::size_t(at)][1] : adj[std::size_t(at)][0];
        if (used[std::size_t(next)]) break;
        e = next;
      }
      std::vector<cv::Point2f> simple;
      if (chain.size() > 2)
        cv::approxPolyDP(chain, simple, o.simplify_px, false);
      else
        simple = chain;
      StrokeGraph::Edge edge;
      edge.a = gnode(start);
      edge.b = gnode(at);
      for (const auto& p : simple) edge.points.push_back(to_mm(p));
      edge.points.front() = out.graph.nodes[std::size_t(edge.a)];
      edge.points.back() = out.graph.nodes[std::size_t(edge.b)];
      out.graph.edges.push_back(std::move(edge));
    };
    for (std::size_t v = 0; v < m.pos.size(); ++v) {
      if (adj[v].size() == 2) continue;
      for (const int e : adj[v])
        if (!used[std::size_t(e)]) walk(int(v), e);
    }
    for (std::size_t e = 0; e < m.edges.size(); ++e)  // loops with no junction or end
      if (!used[e]) walk(m.edges[e].a, int(e));
  }
  return out;
}

}  // namespace aisketch
