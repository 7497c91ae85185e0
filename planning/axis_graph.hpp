// One ink component's medial axis as a plain multigraph in sketch pixels (internal to planning/): what
// the CGAL axis builders produce and the spur pruning, junction merging and tip following work on.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

struct AxisGraph {
  std::vector<cv::Point2d> pos;
  std::vector<double> time;  // distance to the outline: the local half-width
  struct Edge {
    int a, b;
    bool alive = true;
  };
  std::vector<Edge> edges;

  std::vector<std::vector<int>> adjacency() const {
    std::vector<std::vector<int>> adj(pos.size());
    for (std::size_t e = 0; e < edges.size(); ++e) {
      if (!edges[e].alive) continue;
      adj[std::size_t(edges[e].a)].push_back(int(e));
      adj[std::size_t(edges[e].b)].push_back(int(e));
    }
    return adj;
  }
  int other(int e, int v) const {
    return edges[std::size_t(e)].a == v ? edges[std::size_t(e)].b : edges[std::size_t(e)].a;
  }
  double length(int e) const {
    return cv::norm(pos[std::size_t(edges[std::size_t(e)].a)] - pos[std::size_t(edges[std::size_t(e)].b)]);
  }
};

}  // namespace aisketch
