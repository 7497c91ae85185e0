// Ordering invariants on random instances: every stroke drawn exactly once, moves chain the pen from
// home through every stroke and back, and each choice is the nearest available end.
#include <gtest/gtest.h>

#include <random>

#include "solvers/greedy_order.hpp"

namespace aisketch {
namespace {

std::vector<Stroke> random_strokes(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0, 160);
  std::uniform_int_distribution<int> len(1, 6);
  std::bernoulli_distribution closed(0.2);
  std::vector<Stroke> out;
  for (int i = 0; i < n; ++i) {
    Stroke s;
    s.closed = closed(rng);
    const int m = s.closed ? 3 + len(rng) : len(rng);
    for (int k = 0; k < m; ++k) s.points.emplace_back(u(rng), u(rng));
    out.push_back(s);
  }
  return out;
}

TEST(GreedyOrder, CoversEveryStrokeOnceAndChainsTheMoves) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(0, 60)(rng);
    const Vec2 home(80, -40);
    const Plan plan = order_greedy(random_strokes(rng, n), home);
    ASSERT_EQ(plan.steps.size(), std::size_t(n));
    std::vector<int> seen(n, 0);
    for (const auto& s : plan.steps) ++seen[s.stroke];
    for (int c : seen) EXPECT_EQ(c, 1);
    ASSERT_EQ(plan.moves.size(), std::size_t(n) + 1);
    Vec2 pen = home;
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
      const auto pts = plan.drawn_points(plan.steps[k]);
      EXPECT_EQ(plan.moves[k].from, pen);
      EXPECT_EQ(plan.moves[k].to, pts.front());
      if (plan.strokes[plan.steps[k].stroke].closed) {
        EXPECT_EQ(pts.front(), pts.back());
      }
      pen = pts.back();
    }
    EXPECT_EQ(plan.moves.back().from, pen);
    EXPECT_EQ(plan.moves.back().to, home);
  }
}

TEST(GreedyOrder, EachStepStartsAtTheNearestRemainingEnd) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    const Plan plan = order_greedy(random_strokes(rng, 30), Vec2(0, 0));
    Vec2 pen(0, 0);
    for (std::size_t k = 0; k < plan.steps.size(); ++k) {
      const Vec2 start = plan.drawn_points(plan.steps[k]).front();
      for (std::size_t j = k + 1; j < plan.steps.size(); ++j) {
        const Stroke& other = plan.strokes[plan.steps[j].stroke];
        if (other.closed) {
          for (const auto& p : other.points) EXPECT_GE((p - pen).norm() + 1e-12, (start - pen).norm());
        } else {
          EXPECT_GE((other.points.front() - pen).norm() + 1e-12, (start - pen).norm());
          EXPECT_GE((other.points.back() - pen).norm() + 1e-12, (start - pen).norm());
        }
      }
      pen = plan.drawn_points(plan.steps[k]).back();
    }
  }
}

TEST(GreedyOrder, ReversesAStrokeWhoseFarEndIsNearer) {
  Stroke s;
  s.points = {{100, 0}, {50, 0}, {1, 0}};
  const Plan plan = order_greedy({s}, Vec2(0, 0));
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_TRUE(plan.steps[0].reversed);
  EXPECT_EQ(plan.drawn_points(plan.steps[0]).front(), Vec2(1, 0));
}

TEST(PlanDrawnPoints, ClosedStrokesRunOnceAroundFromTheirStartVertex) {
  Plan plan;
  Stroke s;
  s.closed = true;
  s.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  plan.strokes = {s};
  const auto fwd = plan.drawn_points({0, false, 2});
  const auto rev = plan.drawn_points({0, true, 2});
  ASSERT_EQ(fwd.size(), 5u);
  EXPECT_EQ(fwd[0], Vec2(1, 1));
  EXPECT_EQ(fwd[1], Vec2(0, 1));
  EXPECT_EQ(fwd[4], Vec2(1, 1));
  EXPECT_EQ(rev[1], Vec2(1, 0));
  EXPECT_EQ(rev[4], Vec2(1, 1));
}

}  // namespace
}  // namespace aisketch
