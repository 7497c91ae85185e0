// A static 2-D k-d tree over labelled points with removal, for nearest-end greedy construction and
// k-nearest-neighbour candidate lists. (CGAL's Kd_tree is exact but rebuilds on removal; this one
// keeps live counts per subtree so removal is O(log n) and queries skip emptied branches.)
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace aisketch {

class PointIndex {
 public:
  explicit PointIndex(std::vector<Vec2> points);

  // Index of the nearest live point, or -1 when none is left.
  int nearest(const Vec2& q) const;
  // Up to k nearest live points, nearest first.
  std::vector<int> k_nearest(const Vec2& q, int k) const;
  void remove(int point);
  bool alive(int point) const { return alive_[std::size_t(point)] != 0; }
  std::size_t size() const { return live_; }
  const Vec2& point(int i) const { return pts_[std::size_t(i)]; }

 private:
  struct Node {
    int begin = 0, end = 0;  // range in order_
    int left = -1, right = -1;
    int axis = 0;
    double split = 0.0;
    int live = 0;
  };
  int build(int begin, int end, int depth);
  std::vector<Vec2> pts_;
  std::vector<int> order_;    // point indices, leaves hold contiguous ranges
  std::vector<int> leaf_of_;  // leaf node of each point
  std::vector<int> parent_;
  std::vector<Node> nodes_;
  std::vector<uint8_t> alive_;
  std::size_t live_ = 0;
};

}  // namespace aisketch
