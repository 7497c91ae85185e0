#include "planning/thinning_tracer.hpp"

#include <array>
#include <unordered_set>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace aisketch {

namespace {

const std::array<cv::Point, 8> kNeighbours{{{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

// Skeleton adjacency without the diagonal short-cuts of staircases: a diagonal step counts only when
// neither pixel of the 4-connected detour is on, so a one-pixel line has degree 2 everywhere inside.
class SkeletonGraph {
 public:
  explicit SkeletonGraph(const cv::Mat& skel) : on_(skel) {}

  bool on(cv::Point p) const { return p.x >= 0 && p.y >= 0 && p.x < on_.cols && p.y < on_.rows && on_.at<uchar>(p) != 0; }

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
      if (!closed && (i == 0 || i + 1 == n)) { next[i] = c[i]; continue; }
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
      g.for_each_neighbour(p, [&](cv::Point q) { if (first.x < 0) first = q; });
      if (first.x < 0) continue;
      chains.push_back(walk(p, first));
      is_closed.push_back(chains.back().front() == chains.back().back());
    }
  if (closed) *closed = std::move(is_closed);
  return chains;
}

std::vector<Stroke> extract_strokes_by_thinning(const SketchRaster& sketch, const ThinningTracerOptions& options) {
  std::vector<Stroke> strokes;
  if (sketch.ink.empty() || cv::countNonZero(sketch.ink) == 0) return strokes;
  cv::Mat padded, skeleton;
  cv::copyMakeBorder(sketch.ink, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::ximgproc::thinning(padded, skeleton, cv::ximgproc::THINNING_GUOHALL);
  skeleton = skeleton(cv::Rect(1, 1, sketch.ink.cols, sketch.ink.rows)).clone();

  std::vector<bool> closed;
  const auto chains = trace_skeleton(skeleton, &closed);
  strokes.reserve(chains.size());
  for (std::size_t i = 0; i < chains.size(); ++i) {
    Stroke s;
    s.closed = closed[i];
    std::vector<cv::Point2f> chain(chains[i].begin(), chains[i].end());
    if (s.closed) chain.pop_back();
    if (!s.closed && chain.size() > 1 && chain_length(chain) <= 1.5) {  // a speck: one dot at its middle
      cv::Point2f mid(0, 0);
      for (const auto& p : chain) mid += p;
      chain = {mid * (1.0f / float(chain.size()))};
    }
    smooth_chain(chain, s.closed, options.smooth_passes);
    std::vector<cv::Point2f> simple;
    if (chain.size() > 2) cv::approxPolyDP(chain, simple, options.simplify_px, s.closed);
    else simple = chain;
    if (s.closed && simple.size() < 3) s.closed = false;
    for (const cv::Point2f& p : simple) s.points.push_back(sketch.px_to_mm(Vec2(p.x + 0.5, p.y + 0.5)));
    strokes.push_back(std::move(s));
  }
  return strokes;
}

}  // namespace aisketch
