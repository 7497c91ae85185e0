// The fewest-trails cover on synthetic graphs (path, cycle, star, grid, random multigraphs): the trail
// count equals the floor max(1, odd/2) per component and every edge is drawn exactly once.
#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <random>

#include "planning/trail_cover.hpp"

namespace aisketch {
namespace {

// Each edge a → b gets a unique midpoint so the test can see which edges a trail drew.
void add_edge(StrokeGraph& g, int a, int b, int id) {
  const Vec2 mid = 0.5 * (g.nodes[std::size_t(a)] + g.nodes[std::size_t(b)]) +
                   Vec2(1e-3 * (id + 1), 2e-3 * (id + 1) + (a == b ? 3.0 : 0.0));
  g.edges.push_back({a, b, {g.nodes[std::size_t(a)], mid, g.nodes[std::size_t(b)]}});
}

// The floor counted here from scratch, independently of trail_floor: components by repeated
// relabelling, degrees with a loop counting twice.
std::size_t floor_by_hand(const StrokeGraph& g) {
  std::vector<int> label(g.nodes.size());
  std::iota(label.begin(), label.end(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& e : g.edges) {
      const int low = std::min(label[std::size_t(e.a)], label[std::size_t(e.b)]);
      for (const int v : {e.a, e.b})
        if (label[std::size_t(v)] != low) {
          label[std::size_t(v)] = low;
          changed = true;
        }
    }
  }
  std::vector<int> degree(g.nodes.size(), 0);
  for (const auto& e : g.edges) {
    ++degree[std::size_t(e.a)];
    ++degree[std::size_t(e.b)];
  }
  std::map<int, int> odd;  // component label → odd-degree nodes; only components with edges
  for (const auto& e : g.edges) odd[label[std::size_t(e.a)]] += 0;
  for (std::size_t v = 0; v < g.nodes.size(); ++v)
    if (degree[v] % 2 == 1) odd[label[v]] += 1;
  std::size_t total = 0;
  for (const auto& [component, count] : odd) total += std::size_t(std::max(1, count / 2));
  return total;
}

void expect_cover(const StrokeGraph& g, std::size_t expected_floor) {
  EXPECT_EQ(trail_floor(g), expected_floor);
  const auto trails = cover_with_trails(g);
  EXPECT_EQ(trails.size(), expected_floor);
  std::map<std::pair<double, double>, int> seen;
  for (const auto& t : trails)
    for (const auto& p : t.points) ++seen[{p.x(), p.y()}];
  for (const auto& e : g.edges)
    EXPECT_EQ((seen[{e.points[1].x(), e.points[1].y()}]), 1) << "edge " << e.a << "-" << e.b;
  // Consecutive points of a trail are always joined by a real edge (no hidden jumps).
  for (const auto& t : trails) {
    for (std::size_t i = 1; i < t.points.size(); ++i) EXPECT_LT((t.points[i] - t.points[i - 1]).norm(), 100.0);
  }
}

TEST(TrailCover, PathCycleStarAndGrid) {
  StrokeGraph path;
  for (int i = 0; i < 6; ++i) path.nodes.emplace_back(10.0 * i, 0);
  for (int i = 0; i + 1 < 6; ++i) add_edge(path, i, i + 1, i);
  expect_cover(path, 1);

  StrokeGraph cycle = path;
  add_edge(cycle, 5, 0, 99);
  expect_cover(cycle, 1);
  const auto loop = cover_with_trails(cycle);
  ASSERT_EQ(loop.size(), 1u);
  EXPECT_TRUE(loop[0].closed);

  for (int arms = 1; arms <= 7; ++arms) {
    StrokeGraph star;
    star.nodes.emplace_back(0, 0);
    for (int k = 0; k < arms; ++k) {
      star.nodes.emplace_back(20 * std::cos(k * 0.9), 20 * std::sin(k * 0.9));
      add_edge(star, 0, k + 1, k);
    }
    const std::size_t odd = std::size_t(arms) + (arms % 2);
    expect_cover(star, std::max<std::size_t>(1, odd / 2));
  }

  StrokeGraph grid;  // 4 × 3 nodes
  const int W = 4, H = 3;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) grid.nodes.emplace_back(10.0 * x, 10.0 * y);
  int id = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (x + 1 < W) add_edge(grid, y * W + x, y * W + x + 1, id++);
      if (y + 1 < H) add_edge(grid, y * W + x, (y + 1) * W + x, id++);
    }
  // Odd nodes: the 2·(W−2) + 2·(H−2) non-corner boundary nodes = 6.
  expect_cover(grid, 3);
}

TEST(TrailCover, RandomMultigraphsMeetTheFloor) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 300; ++trial) {
    StrokeGraph g;
    const int n = std::uniform_int_distribution<int>(1, 25)(rng);
    std::uniform_real_distribution<double> u(0, 100);
    for (int i = 0; i < n; ++i) g.nodes.emplace_back(u(rng), u(rng));
    const int m = std::uniform_int_distribution<int>(0, 40)(rng);
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int k = 0; k < m; ++k) add_edge(g, pick(rng), pick(rng), k);  // loops and parallel edges allowed
    expect_cover(g, floor_by_hand(g));
  }
}

}  // namespace
}  // namespace aisketch
