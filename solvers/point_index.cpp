#include "solvers/point_index.hpp"

#include <algorithm>
#include <limits>
#include <queue>

namespace aisketch {

namespace {
constexpr int kLeafSize = 8;
}

PointIndex::PointIndex(std::vector<Vec2> points) : pts_(std::move(points)) {
  const int n = int(pts_.size());
  order_.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) order_[std::size_t(i)] = i;
  leaf_of_.assign(std::size_t(n), -1);
  alive_.assign(std::size_t(n), 1);
  live_ = std::size_t(n);
  nodes_.reserve(std::size_t(2 * n / kLeafSize + 2));
  if (n > 0) build(0, n, 0);
  parent_.assign(nodes_.size(), -1);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].left >= 0) parent_[std::size_t(nodes_[i].left)] = int(i);
    if (nodes_[i].right >= 0) parent_[std::size_t(nodes_[i].right)] = int(i);
  }
}

int PointIndex::build(int begin, int end, int depth) {
  const int id = int(nodes_.size());
  nodes_.push_back(Node{begin, end, -1, -1, 0, 0.0, end - begin});
  if (end - begin <= kLeafSize) {
    for (int i = begin; i < end; ++i) leaf_of_[std::size_t(order_[std::size_t(i)])] = id;
    return id;
  }
  Vec2 lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max()), hi = -lo;
  for (int i = begin; i < end; ++i) {
    lo = lo.cwiseMin(pts_[std::size_t(order_[std::size_t(i)])]);
    hi = hi.cwiseMax(pts_[std::size_t(order_[std::size_t(i)])]);
  }
  const int axis = (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0 : 1;
  (void)depth;
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return pts_[std::size_t(a)][axis] < pts_[std::size_t(b)][axis]; });
  const double split = pts_[std::size_t(order_[std::size_t(mid)])][axis];
  const int left = build(begin, mid, depth + 1);
  const int right = build(mid, end, depth + 1);
  nodes_[std::size_t(id)].axis = axis;
  nodes_[std::size_t(id)].split = split;
  nodes_[std::size_t(id)].left = left;
  nodes_[std::size_t(id)].right = right;
  return id;
}

void PointIndex::remove(int point) {
  if (!alive_[std::size_t(point)]) return;
  alive_[std::size_t(point)] = 0;
  --live_;
  for (int n = leaf_of_[std::size_t(point)]; n >= 0; n = parent_[std::size_t(n)]) --nodes_[std::size_t(n)].live;
}

std::vector<int> PointIndex::k_nearest(const Vec2& q, int k) const {
  std::vector<int> out;
  if (nodes_.empty() || k <= 0 || live_ == 0) return out;
  // Max-heap of the best k found so far.
  std::priority_queue<std::pair<double, int>> best;
  auto worst = [&] { return int(best.size()) < k ? std::numeric_limits<double>::infinity() : best.top().first; };
  std::vector<std::pair<int, double>> stack{{0, 0.0}};
  while (!stack.empty()) {
    const auto [id, bound] = stack.back();
    stack.pop_back();
    const Node& nd = nodes_[std::size_t(id)];
    if (nd.live == 0 || bound > worst()) continue;
    if (nd.left < 0) {
      for (int i = nd.begin; i < nd.end; ++i) {
        const int p = order_[std::size_t(i)];
        if (!alive_[std::size_t(p)]) continue;
        const double d = (pts_[std::size_t(p)] - q).squaredNorm();
        if (d < worst()) {
          best.emplace(d, p);
          if (int(best.size()) > k) best.pop();
        }
      }
      continue;
    }
    const double diff = q[nd.axis] - nd.split;
    const int near = diff < 0 ? nd.left : nd.right, far = diff < 0 ? nd.right : nd.left;
    stack.emplace_back(far, std::max(bound, diff * diff));
    stack.emplace_back(near, bound);
  }
  out.resize(best.size());
  for (std::size_t i = out.size(); i-- > 0;) {
    out[i] = best.top().second;
    best.pop();
  }
  return out;
}

int PointIndex::nearest(const Vec2& q) const {
  const auto v = k_nearest(q, 1);
  return v.empty() ? -1 : v.front();
}

}  // namespace aisketch
