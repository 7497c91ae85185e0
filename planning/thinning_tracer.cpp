#include "planning/thinning_tracer.hpp"

#include <array>
#include <unordered_map>
#include <unordered_set>

#include <opencv2/imgproc.hpp>

#include "core/ink_thinning.hpp"
#include "planning/stroke_ends.hpp"
#include "planning/trail_cover.hpp"

namespace aisketch {

namespace {

const std::array<cv::Point, 8> kNeighbours{{{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

// Skeleton adjacency without the diagonal short-cuts of staircases: a diagonal step counts only when
// neither pixel of the 4-connected detour is on, so a one-pixel line has degree 2 everywhere inside.
class SkeletonGraph {
 public:
  explicit SkeletonGraph(const cv::Mat& skel) : on_(skel) {}

  bool on(cv::Point p) const {
    return p.x >= 0 && p.y >= 0 && p.x < on_.cols && p.y < on_.rows && on_.at<uchar>(p) != 0;
  }

  template <class F>
  void for_each_neighbour(cv::Point p, F&& f) const {
    for (const cv::Point d : kNeighbours) {
      const cv::Point q = p + d;
      if (!on(q)) continue;
      if (d.x != 0 && d.y != 0 && (on(p + cv::Point(d.x, 0)) || on(p + cv::Point(0, d.y)))) continue;
      f(q);
    }
  }
  int degree(cv::Point p) const {
    int n = 0;
    for_each_neighbour(p, [&](cv::Point) { ++n; });
    return n;
  }

 private:
  const cv::Mat& on_;
};

bool is_node_pixel(const cv::Mat& skel, cv::Point p) { return SkeletonGraph(skel).degree(p) != 2; }

uint64_t edge_key(cv::Point a, cv::Point b, int cols) {
  uint64_t ia = uint64_t(a.y) * uint64_t(cols) + uint64_t(a.x), ib = uint64_t(b.y) * uint64_t(cols) + uint64_t(b.x);
  if (ia > ib) std::swap(ia, ib);
  return (ia << 32) | ib;
}

double chain_length(const std::vector<cv::Point2f>& c) {
  double total = 0;
  for (std::size_t i = 1; i < c.size(); ++i) total += cv::norm(c[i] - c[i - 1]);
  return total;
}

// Binomial smoothing along a chain; the ends of open chains (junctions, tips) stay where they are.
void smooth_chain(std::vector<cv::Point2f>& c, bool closed, int passes) {
  const std::size_t n = c.size();
  if (n < 3) return;
  std::vector<cv::Point2f> next(n);
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n)) {
        next[i] = c[i];
        continue;
      }
      const cv::Point2f& a = c[(i + n - 1) % n];
      const cv::Point2f& b = c[(i + 1) % n];
      next[i] = 0.25f * a + 0.5f * c[i] + 0.25f * b;
    }
    c.swap(next);
  }
}

}  // namespace

std::vector<std::vector<cv::Point>> trace_skeleton(const cv::Mat& skeleton, std::vector<bool>* closed) {
  CV_Assert(skeleton.type() == CV_8UC1);
  SkeletonGraph g(skeleton);
  cv::Mat degree(skeleton.size(), CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> nodes;
  for (int y = 0; y < skeleton.rows; ++y)
    for (int x = 0; x < skeleton.cols; ++x) {
      if (!skeleton.at<uchar>(y, x)) continue;
      const int d = g.degree({x, y});
      degree.at<uchar>(y, x) = uchar(d);
      if (d != 2) nodes.push_back({x, y});
    }

  std::vector<std::vector<cv::Point>> chains;
  std::vector<bool> is_closed;
  std::unordered_set<uint64_t> used;
  cv::Mat visited(skeleton.size(), CV_8UC1, cv::Scalar(0));

  auto walk = [&](cv::Point start, cv::Point next) {
    std::vector<cv::Point> chain{start};
    used.insert(edge_key(start, next, skeleton.cols));
    cv::Point prev = start, cur = next;
    while (true) {
      chain.push_back(cur);
      visited.at<uchar>(cur) = 1;
      if (degree.at<uchar>(cur) != 2 || cur == start) break;
      cv::Point step{-1, -1};
      g.for_each_neighbour(cur, [&](cv::Point q) {
        if (q != prev && step.x < 0 && !used.count(edge_key(cur, q, skeleton.cols))) step = q;
      });
      if (step.x < 0) break;
      used.insert(edge_key(cur, step, skeleton.cols));
      prev = cur;
      cur = step;
    }
    return chain;
  };

  for (const cv::Point n : nodes) {
    visited.at<uchar>(n) = 1;
    if (degree.at<uchar>(n) == 0) {
      chains.push_back({n});
      is_closed.push_back(false);
      continue;
    }
    std::vector<cv::Point> out;
    g.for_each_neighbour(n, [&](cv::Point q) { out.push_back(q); });
    for (const cv::Point q : out) {
      if (used.count(edge_key(n, q, skeleton.cols))) continue;
      chains.push_back(walk(n, q));
      is_closed.push_back(chains.back().front() == chains.back().back() && chains.back().size() > 2);
    }
  }
  // What is left are loops with no junction or end: trace each from any of its pixels.
  for (int y = 0; y < skeleton.rows; ++y)
    for (int x = 0; x < skeleton.cols; ++x) {
      const cv::Point p{x, y};
      if (!skeleton.at<uchar>(p) || visited.at<uchar>(p)) continue;
      visited.at<uchar>(p) = 1;
      cv::Point first{-1, -1};
      g.for_each_neighbour(p, [&](cv::Point q) {
        if (first.x < 0) first = q;
      });
      if (first.x < 0) continue;
      chains.push_back(walk(p, first));
      is_closed.push_back(chains.back().front() == chains.back().back());
    }
  if (closed) *closed = std::move(is_closed);
  return chains;
}

namespace {

// Smoothed and simplified chain in paper millimetres (ends kept).
std::vector<Vec2> chain_to_mm(const std::vector<cv::Point>& pixels, bool closed, const SketchRaster& sketch,
                              const ThinningTracerOptions& o, bool* still_closed) {
  std::vector<cv::Point2f> chain(pixels.begin(), pixels.end());
  if (closed) chain.pop_back();
  if (!closed && chain.size() > 1 && chain_length(chain) <= 1.5) {  // a speck: one dot at its middle
    cv::Point2f mid(0, 0);
    for (const auto& p : chain) mid += p;
    chain = {mid * (1.0f / float(chain.size()))};
  }
  smooth_chain(chain, closed, o.smooth_passes);
  std::vector<cv::Point2f> simple;
  if (chain.size() > 2)
    cv::approxPolyDP(chain, simple, o.simplify_px, closed);
  else
    simple = chain;
  *still_closed = closed && simple.size() >= 3;
  std::vector<Vec2> out;
  for (const cv::Point2f& p : simple) out.push_back(sketch.px_to_mm(Vec2(p.x + 0.5, p.y + 0.5)));
  return out;
}

// Without trail covering: one stroke per traced branch, as the paper's tracer draws them.
std::vector<Stroke> one_stroke_per_chain(const std::vector<std::vector<cv::Point>>& chains,
                                         const std::vector<bool>& closed, const SketchRaster& sketch,
                                         const ThinningTracerOptions& options) {
  std::vector<Stroke> strokes;
  strokes.reserve(chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i) {
    Stroke s;
    s.points = chain_to_mm(chains[i], closed[i], sketch, options, &s.closed);
    strokes.push_back(std::move(s));
  }
  return strokes;
}

// A traced branch between two graph nodes (indices), by its chain of pixels.
struct Branch {
  int a, b;
  std::size_t chain;
};

// The branches as the graph's edges, ends on their nodes exactly; a tiny self-loop is a knot inside a
// junction cluster (drawn by the branches around it) or, alone at its node, a speck: one dot stroke.
void add_branches(const std::vector<Branch>& branches, const std::vector<std::vector<cv::Point>>& chains,
                  const SketchRaster& sketch, const ThinningTracerOptions& options, StrokeGraph& graph,
                  std::vector<Stroke>& strokes) {
  std::vector<int> other_edges(graph.nodes.size(), 0);  // edges at a node that are not tiny self-loops
  for (const Branch& e : branches)
    if (e.a != e.b || chains[e.chain].size() > 3) {
      ++other_edges[std::size_t(e.a)];
      ++other_edges[std::size_t(e.b)];
    }
  for (const Branch& e : branches) {
    StrokeGraph::Edge edge;
    edge.a = e.a;
    edge.b = e.b;
    bool unused;
    edge.points = chain_to_mm(chains[e.chain], false, sketch, options, &unused);
    if (edge.points.size() == 1) edge.points.push_back(edge.points.front());
    edge.points.front() = graph.nodes[std::size_t(edge.a)];  // junctions exact: every branch meets at its node
    edge.points.back() = graph.nodes[std::size_t(edge.b)];
    if (edge.a == edge.b && edge.points.size() < 3) {
      if (other_edges[std::size_t(edge.a)] == 0) {  // a speck on its own: one dot
        Stroke dot;
        dot.points = {graph.nodes[std::size_t(edge.a)]};
        strokes.push_back(std::move(dot));
      }
      continue;
    }
    graph.edges.push_back(std::move(edge));
  }
}

}  // namespace

std::vector<Stroke> extract_strokes_by_thinning(const SketchRaster& sketch, const ThinningTracerOptions& options,
                                                std::size_t* floor) {
  std::vector<Stroke> strokes;
  if (sketch.ink.empty() || cv::countNonZero(sketch.ink) == 0) return strokes;
  cv::Mat padded;
  cv::copyMakeBorder(sketch.ink, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Mat skeleton = thin_ink(padded)(cv::Rect(1, 1, sketch.ink.cols, sketch.ink.rows)).clone();

  std::vector<bool> closed;
  const auto chains = trace_skeleton(skeleton, &closed);
  if (!options.cover_trails) return one_stroke_per_chain(chains, closed, sketch, options);

  // Branches between junction or end pixels become graph edges; adjacent end pixels are one node.
  const int cols = skeleton.cols;
  std::unordered_map<int, int> node_of_pixel;
  std::vector<int> parent;
  auto find = [&](int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
  };
  auto pixel_node = [&](cv::Point p) {
    const int key = p.y * cols + p.x;
    auto it = node_of_pixel.find(key);
    if (it != node_of_pixel.end()) return it->second;
    const int id = int(parent.size());
    parent.push_back(id);
    node_of_pixel.emplace(key, id);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        auto nb = node_of_pixel.find((p.y + dy) * cols + (p.x + dx));
        if (nb != node_of_pixel.end() && nb->second != id) parent[std::size_t(find(nb->second))] = find(id);
      }
    return id;
  };
  struct RawEdge {
    int a, b;
    std::size_t chain;
  };
  std::vector<RawEdge> raw;
  for (std::size_t i = 0; i < chains.size(); ++i) {
    const auto& c = chains[i];
    if (c.size() == 1 || (closed[i] && c.front() == c.back() && !is_node_pixel(skeleton, c.front()))) {
      Stroke s;  // dots and loops without any junction are strokes of their own
      s.points = chain_to_mm(c, closed[i], sketch, options, &s.closed);
      strokes.push_back(std::move(s));
      continue;
    }
    raw.push_back({pixel_node(c.front()), pixel_node(c.back()), i});
  }
  // Node positions: the mean of each merged cluster of end pixels. Only compact clusters (a junction
  // a few pixels across) merge; a long run of junction pixels, as inside dark marks, keeps its pixels
  // as separate nodes joined by the short branches the tracer found between them.
  std::unordered_map<int, cv::Rect> extent;
  for (const auto& [key, id] : node_of_pixel) {
    const cv::Rect px(key % cols, key / cols, 1, 1);
    auto [it, inserted] = extent.emplace(find(id), px);
    if (!inserted) it->second |= px;
  }
  auto node_key = [&](int id) {
    const cv::Rect& r = extent.at(find(id));
    return r.width <= 3 && r.height <= 3 ? find(id) : id;
  };
  std::unordered_map<int, int> compact;
  std::vector<Vec2> sum;
  std::vector<int> count;
  for (const auto& [key, id] : node_of_pixel) {
    auto [it, inserted] = compact.emplace(node_key(id), int(sum.size()));
    if (inserted) {
      sum.emplace_back(0, 0);
      count.push_back(0);
    }
    sum[std::size_t(it->second)] += sketch.px_to_mm(Vec2(key % cols + 0.5, key / cols + 0.5));
    ++count[std::size_t(it->second)];
  }
  StrokeGraph graph;
  for (std::size_t k = 0; k < sum.size(); ++k) graph.nodes.push_back(sum[k] / double(count[k]));
  std::vector<Branch> branches;
  for (const RawEdge& e : raw) branches.push_back({compact.at(node_key(e.a)), compact.at(node_key(e.b)), e.chain});
  add_branches(branches, chains, sketch, options, graph, strokes);
  if (floor) *floor = strokes.size() + trail_floor(graph);  // dots and junction-free loops, then the graph
  if (options.tip_retract_mm > 0) retract_tips(graph, sketch, options.tip_retract_mm, options.keep_tips);
  for (Stroke& s : cover_with_trails(graph)) strokes.push_back(std::move(s));
  return strokes;
}

}  // namespace aisketch
