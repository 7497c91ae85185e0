// Pen-down joins between odd nodes: hand-made cases (a row of dashes, a gap off the ink, a path that
// would only close into a loop, a matching that must avoid a useless loop) and random graphs checked
// against invariants and, on small ones, against every possible matching.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include <opencv2/imgproc.hpp>

#include "planning/disjoint_sets.hpp"
#include "planning/trail_joins.hpp"

namespace aisketch {
namespace {

SketchRaster blank(int w, int h) {
  SketchRaster r;
  r.ink = cv::Mat::zeros(h, w, CV_8UC1);
  r.mm_per_px = 0.2;
  return r;
}

// Node in pixel coordinates, stored in mm.
int node(StrokeGraph& g, const SketchRaster& r, double x, double y) {
  g.nodes.push_back(r.px_to_mm(Vec2(x, y)));
  return int(g.nodes.size()) - 1;
}

void edge(StrokeGraph& g, int a, int b) {
  g.edges.push_back({a, b, {g.nodes[std::size_t(a)], g.nodes[std::size_t(b)]}});
}

void ink_line(SketchRaster& r, cv::Point a, cv::Point b, int thickness = 3) { cv::line(r.ink, a, b, 255, thickness); }

TEST(TrailJoins, ARowOfDashesOnOneInkLineBecomesOneTrail) {
  SketchRaster r = blank(220, 100);
  ink_line(r, {10, 50}, {210, 50});
  StrokeGraph g;
  for (int k = 0; k < 5; ++k)
    edge(g, node(g, r, 10.5 + 40 * k, 50.5), node(g, r, 46.5 + 40 * k, 50.5));  // gaps of 4 px
  ASSERT_EQ(trail_floor(g), 5u);
  const TrailJoinStats st = join_odd_nodes(g, r, {8.0, 0.0});
  EXPECT_EQ(st.joins, 4);
  EXPECT_NEAR(st.joined_mm, 4 * 4 * r.mm_per_px, 1e-9);
  EXPECT_EQ(trail_floor(g), 1u);
  EXPECT_EQ(cover_with_trails(g).size(), 1u);
}

TEST(TrailJoins, AGapOffTheInkIsJoinedOnlyWhenAllowedAndOnlyWithinReach) {
  SketchRaster r = blank(120, 60);
  ink_line(r, {10, 30}, {50, 30});
  ink_line(r, {60, 30}, {100, 30});  // a real gap between the inks
  auto graph = [&] {
    StrokeGraph g;
    edge(g, node(g, r, 10.5, 30.5), node(g, r, 50.5, 30.5));
    edge(g, node(g, r, 60.5, 30.5), node(g, r, 100.5, 30.5));
    return g;
  };
  StrokeGraph on_ink_only = graph();
  EXPECT_EQ(join_odd_nodes(on_ink_only, r, {12.0, 0.0}).joins, 0);
  StrokeGraph allowed = graph();
  EXPECT_EQ(join_odd_nodes(allowed, r, {12.0, 10.0}).joins, 1);
  EXPECT_EQ(trail_floor(allowed), 1u);
  StrokeGraph too_far = graph();
  EXPECT_EQ(join_odd_nodes(too_far, r, {9.0, 10.0}).joins, 0) << "the ends are 10 px apart";
  StrokeGraph off = graph();
  EXPECT_EQ(join_odd_nodes(off, r, {0.0, 100.0}).joins, 0) << "reach 0 turns joins off";
}

TEST(TrailJoins, APathIsNotClosedIntoALoop) {
  SketchRaster r = blank(100, 100);
  cv::circle(r.ink, {50, 50}, 30, 255, 3);
  StrokeGraph g;  // a C: the circle without a short arc, its two ends 4 px apart on the ink
  const int n = 40;
  std::vector<int> ids;
  for (int k = 0; k < n; ++k) {
    const double t = 0.13 + (2 * M_PI - 0.26) * k / (n - 1);
    ids.push_back(node(g, r, 50.5 + 30 * std::cos(t), 50.5 + 30 * std::sin(t)));
  }
  for (int k = 0; k + 1 < n; ++k) edge(g, ids[std::size_t(k)], ids[std::size_t(k + 1)]);
  const TrailJoinStats st = join_odd_nodes(g, r, {10.0, 0.0});
  EXPECT_EQ(st.joins, 0);
  EXPECT_EQ(st.candidates, 0);
  EXPECT_EQ(g.edges.size(), std::size_t(n - 1));
}

TEST(TrailJoins, AMatchingThatOnlyClosesALoopGivesWayToOneThatSavesTwoLifts) {
  // Two parallel bars u1–v1 and u2–v2 and a third bar below the first. The shortest two joins
  // (u1–u2, v1–v2) would make the two bars one loop and save a single lift; u1–u2 with v1–w chains all
  // three into one trail.
  SketchRaster r = blank(100, 160);
  cv::rectangle(r.ink, cv::Rect(40, 10, 24, 130), 255, cv::FILLED);
  StrokeGraph g;
  const int u1 = node(g, r, 50.5, 20.5), v1 = node(g, r, 50.5, 80.5);
  const int u2 = node(g, r, 53.5, 20.5), v2 = node(g, r, 54.5, 80.5);
  const int w = node(g, r, 50.5, 86.5), w2 = node(g, r, 50.5, 130.5);
  edge(g, u1, v1);
  edge(g, u2, v2);
  edge(g, w, w2);
  ASSERT_EQ(trail_floor(g), 3u);
  const TrailJoinStats st = join_odd_nodes(g, r, {8.0, 0.0});
  EXPECT_EQ(st.joins, 2);
  EXPECT_EQ(trail_floor(g), 1u);
}

struct RandomCase {
  SketchRaster sketch;
  StrokeGraph graph;
};

// Random bars drawn on the ink, some sharing nodes (junctions), in a small raster.
RandomCase random_case(std::mt19937& rng, int bars) {
  RandomCase c{blank(120, 120), {}};
  std::uniform_real_distribution<double> u(5, 115);
  for (int k = 0; k < bars; ++k) {
    const int a =
        (k > 0 && rng() % 3 == 0) ? int(rng() % c.graph.nodes.size()) : node(c.graph, c.sketch, u(rng), u(rng));
    const Vec2 pa = c.sketch.mm_to_px(c.graph.nodes[std::size_t(a)]);
    const int b = node(c.graph, c.sketch, std::clamp(pa.x() + u(rng) / 4 - 15, 1.0, 119.0),
                       std::clamp(pa.y() + u(rng) / 4 - 15, 1.0, 119.0));
    edge(c.graph, a, b);
    const Vec2 pb = c.sketch.mm_to_px(c.graph.nodes[std::size_t(b)]);
    ink_line(c.sketch, cv::Point(int(pa.x()), int(pa.y())), cv::Point(int(pb.x()), int(pb.y())), 1 + int(rng() % 4));
  }
  return c;
}

std::vector<int> degrees(const StrokeGraph& g) {
  std::vector<int> d(g.nodes.size(), 0);
  for (const auto& e : g.edges) ++d[std::size_t(e.a)], ++d[std::size_t(e.b)];
  return d;
}

TEST(TrailJoins, RandomGraphsKeepEveryEdgeAndSaveOneLiftPerJoin) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    RandomCase c = random_case(rng, 1 + int(rng() % 14));
    const StrokeGraph before = c.graph;
    const std::vector<int> deg = degrees(before);
    const TrailJoinOptions o{2.0 + double(rng() % 20), double(rng() % 2 ? 0 : 3), 2 + int(rng() % 12)};
    const TrailJoinStats st = join_odd_nodes(c.graph, c.sketch, o);
    const std::string label = "trial " + std::to_string(trial);
    ASSERT_EQ(c.graph.edges.size(), before.edges.size() + std::size_t(st.joins)) << label;
    for (std::size_t e = 0; e < before.edges.size(); ++e)
      EXPECT_EQ(c.graph.edges[e].points, before.edges[e].points) << label;
    std::vector<int> joined(before.nodes.size(), 0);
    double length = 0;
    for (std::size_t e = before.edges.size(); e < c.graph.edges.size(); ++e) {
      const auto& j = c.graph.edges[e];
      EXPECT_NE(j.a, j.b) << label;
      EXPECT_EQ(deg[std::size_t(j.a)] % 2, 1) << label << ": joins start at odd nodes";
      EXPECT_EQ(deg[std::size_t(j.b)] % 2, 1) << label;
      EXPECT_EQ(++joined[std::size_t(j.a)], 1) << label << ": a node is joined once at most";
      EXPECT_EQ(++joined[std::size_t(j.b)], 1) << label;
      const double d = (j.points.back() - j.points.front()).norm();
      EXPECT_LE(d, o.reach_px * c.sketch.mm_per_px + 1e-9) << label;
      length += d;
      if (o.off_ink_px == 0) {  // its midpoint lies on the ink grown by a pixel
        const Vec2 m = c.sketch.mm_to_px(0.5 * (j.points.front() + j.points.back()));
        cv::Mat grown;
        cv::dilate(c.sketch.ink, grown, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
        EXPECT_TRUE(grown.at<uchar>(int(m.y()), int(m.x()))) << label;
      }
    }
    EXPECT_NEAR(length, st.joined_mm, 1e-9) << label;
    EXPECT_EQ(trail_floor(c.graph) + std::size_t(st.joins), trail_floor(before))
        << label << ": every join saves a lift";
    EXPECT_EQ(cover_with_trails(c.graph).size(), trail_floor(c.graph)) << label;
  }
}

// The fewest trails any set of joins (a matching over the allowed pairs) can reach, by enumeration.
std::size_t best_floor(const StrokeGraph& g, const std::vector<std::pair<int, int>>& allowed) {
  std::size_t best = trail_floor(g);
  std::vector<char> used(g.nodes.size(), 0);
  StrokeGraph work = g;
  std::function<void(std::size_t)> go = [&](std::size_t k) {
    best = std::min(best, trail_floor(work));
    for (std::size_t i = k; i < allowed.size(); ++i) {
      const auto [a, b] = allowed[i];
      if (used[std::size_t(a)] || used[std::size_t(b)]) continue;
      used[std::size_t(a)] = used[std::size_t(b)] = 1;
      edge(work, a, b);
      go(i + 1);
      work.edges.pop_back();
      used[std::size_t(a)] = used[std::size_t(b)] = 0;
    }
  };
  go(0);
  return best;
}

TEST(TrailJoins, SmallRandomGraphsAlmostAlwaysReachTheBestFloorAnyMatchingCan) {
  std::mt19937 rng(3);
  int matched_best = 0, worse = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RandomCase c = random_case(rng, 1 + int(rng() % 7));
    c.sketch.ink.setTo(255);  // everything on the ink: the allowed pairs are the odd ones within reach
    const double reach = 10.0 + double(rng() % 30);
    const std::vector<int> deg = degrees(c.graph);
    std::vector<std::pair<int, int>> allowed;
    for (std::size_t a = 0; a < c.graph.nodes.size(); ++a)
      for (std::size_t b = a + 1; b < c.graph.nodes.size(); ++b) {
        const double d = (c.graph.nodes[a] - c.graph.nodes[b]).norm();
        if (deg[a] % 2 && deg[b] % 2 && d > 1e-9 && d <= reach * c.sketch.mm_per_px)
          allowed.emplace_back(int(a), int(b));
      }
    if (allowed.size() > 14) continue;
    const std::size_t best = best_floor(c.graph, allowed);
    join_odd_nodes(c.graph, c.sketch, {reach, 0.0});
    const std::size_t ours = trail_floor(c.graph);
    EXPECT_GE(ours, best) << "trial " << trial;
    EXPECT_LE(ours, best + 1) << "trial " << trial;
    (ours == best ? matched_best : worse) += 1;
  }
  // The rounds of matching are a heuristic for joins whose components close into loops: rarely, a
  // different matching would have saved one lift more.
  EXPECT_GT(matched_best + worse, 200);
  EXPECT_LE(worse, (matched_best + worse) / 50);
}

}  // namespace
}  // namespace aisketch
