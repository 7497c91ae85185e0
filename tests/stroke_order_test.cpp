// Ordering on random instances: every mode draws every stroke exactly once with its geometry kept,
// the exact solver beats or ties every heuristic, no order beats the lower bound, local search never
// makes a tour worse, and time limits hold.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>

#include "solvers/exact_order.hpp"
#include "solvers/greedy_edge_order.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/local_search.hpp"
#include "solvers/order_bound.hpp"
#include "solvers/point_index.hpp"
#include "solvers/stroke_order.hpp"
#include "solvers/tour.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

std::vector<Stroke> random_strokes(std::mt19937& rng, int n, double closed_share = 0.2) {
  std::uniform_real_distribution<double> u(0, 160);
  std::uniform_int_distribution<int> len(1, 5);
  std::bernoulli_distribution closed(closed_share);
  std::vector<Stroke> out;
  for (int i = 0; i < n; ++i) {
    Stroke s;
    s.closed = closed(rng);
    const Vec2 c(u(rng), u(rng));
    const int m = s.closed ? 3 + len(rng) : len(rng);
    for (int k = 0; k < m; ++k) s.points.push_back(c + Vec2(u(rng), u(rng)) * 0.1);
    out.push_back(s);
  }
  return out;
}

// The multiset of segments a plan draws, direction-free: reordering and reversing must keep it.
std::vector<std::array<double, 4>> drawn_segments(const Plan& plan) {
  std::vector<std::array<double, 4>> segs;
  for (const auto& step : plan.steps) {
    const auto pts = plan.drawn_points(step);
    if (pts.size() == 1) segs.push_back({pts[0].x(), pts[0].y(), pts[0].x(), pts[0].y()});
    for (std::size_t i = 1; i < pts.size(); ++i) {
      Vec2 a = pts[i - 1], b = pts[i];
      if (b.x() < a.x() || (b.x() == a.x() && b.y() < a.y())) std::swap(a, b);
      segs.push_back({a.x(), a.y(), b.x(), b.y()});
    }
  }
  std::sort(segs.begin(), segs.end());
  return segs;
}

std::vector<std::array<double, 4>> source_segments(const std::vector<Stroke>& strokes) {
  Plan p;
  p.strokes = strokes;
  for (std::size_t i = 0; i < strokes.size(); ++i) p.steps.push_back({i, false, 0});
  return drawn_segments(p);
}

class StrokeOrder : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());
  PenUpTimeCost time_cost{profile};
  DistanceCost distance;
};

TEST_F(StrokeOrder, EveryModeDrawsEveryStrokeOnceAndKeepsGeometry) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = std::uniform_int_distribution<int>(0, 80)(rng);
    const auto strokes = random_strokes(rng, n);
    for (const auto& mode : order_mode_names()) {
      OrderOptions o;
      o.mode = parse_order_mode(mode);
      o.time_limit_ms = 5;
      OrderStats stats;
      const Plan plan = order_strokes(strokes, Vec2(80, 170), time_cost, o, &stats);
      ASSERT_EQ(plan.steps.size(), strokes.size());
      check_permutation(plan.steps, plan.strokes);
      EXPECT_EQ(drawn_segments(plan), source_segments(strokes)) << mode;
      EXPECT_EQ(plan.moves.size(), std::size_t(n) + 1);
      EXPECT_LE(stats.bound, stats.pen_up_cost * (1 + 1e-9) + 1e-9) << mode;
    }
  }
}

TEST_F(StrokeOrder, ExactBeatsOrTiesEveryHeuristicAndNoneBeatsTheBound) {
  std::mt19937 rng(22);
  double gap_sum = 0, bound_share = 0, distance_share = 0;
  int instances = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 9)(rng);
    const auto strokes = random_strokes(rng, n, 0.25);
    const Vec2 home(80, 170);
    const ExactOrder best = exact_order(strokes, home, time_cost);
    const Tour exact_tour(strokes, home, best.steps);
    EXPECT_NEAR(exact_tour.total(time_cost), best.cost, 1e-9);
    const OrderBound bound = order_lower_bound(strokes, home, time_cost);
    EXPECT_LE(bound.value, best.cost * (1 + 1e-9));
    bound_share += bound.value / best.cost;
    // The same under the straight-line distance, whose exact optimum is another order.
    const ExactOrder shortest = exact_order(strokes, home, distance);
    const double by_distance = order_lower_bound(strokes, home, distance).value;
    EXPECT_LE(by_distance, shortest.cost * (1 + 1e-9));
    distance_share += by_distance / shortest.cost;
    for (const std::string mode : {"file", "greedy", "greedy-distance+2opt"}) {
      OrderOptions o;
      o.mode = parse_order_mode(mode);
      OrderStats s;
      order_strokes(strokes, home, time_cost, o, &s);
      EXPECT_GE(s.pen_up_cost, best.cost - 1e-9) << mode;
    }
    // The local search alone (exact shortcut off) against the optimum.
    OrderOptions o;
    o.exact_up_to = 0;
    o.time_limit_ms = 20;
    o.max_kicks = 200;
    OrderStats s;
    order_strokes(strokes, home, time_cost, o, &s);
    EXPECT_GE(s.pen_up_cost, best.cost - 1e-9);
    gap_sum += (s.pen_up_cost - best.cost) / best.cost;
    ++instances;
  }
  EXPECT_LT(gap_sum / instances, 0.01) << "mean gap of the local search to the optimum";
  // Tight as well as valid: the stroke-end Held–Karp bound sits close under the optimum on average.
  EXPECT_GT(bound_share / instances, 0.97) << "mean bound over the optimum (time)";
  EXPECT_GT(distance_share / instances, 0.96) << "mean bound over the optimum (distance)";
}

TEST_F(StrokeOrder, BoundHoldsOnLargerInstancesForBothMethods) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 6; ++trial) {
    const auto strokes = random_strokes(rng, 400);
    OrderOptions o;
    o.time_limit_ms = 30;
    OrderStats s;
    order_strokes(strokes, Vec2(0, 0), time_cost, o, &s);
    BoundOptions dense, sparse;
    sparse.dense_limit = 10;
    const double hk = order_lower_bound(strokes, Vec2(0, 0), time_cost, dense).value;
    const double dt = order_lower_bound(strokes, Vec2(0, 0), time_cost, sparse).value;
    EXPECT_LE(hk, s.pen_up_cost);
    EXPECT_LE(dt, s.pen_up_cost);
    EXPECT_GE(hk, dt * (1 - 1e-6)) << "subgradient ascent starts from the plain 1-tree";
  }
}

TEST_F(StrokeOrder, LocalSearchNeverMakesATourWorseAndBeatsGreedyOnDistance) {
  std::mt19937 rng(24);
  for (int trial = 0; trial < 20; ++trial) {
    const auto strokes = random_strokes(rng, 300, 0.1);
    Tour tour(strokes, Vec2(0, 0), greedy_steps(strokes, Vec2(0, 0)));
    const double before = tour.total(distance);
    LocalSearchOptions ls;
    ls.time_limit_ms = 1e9;
    ls.max_kicks = 100;
    const auto r = improve_tour(tour, distance, ls);
    EXPECT_NEAR(r.end_cost, tour.total(distance), 1e-6);
    EXPECT_LT(tour.total(distance), before * 0.97);
    check_permutation(tour.steps(), strokes);
  }
}

// The LK phase runs after the 2-opt and Or-opt descents and only ever takes a chain with a positive
// closed gain, so without kicks it ends at or below the Or-opt optimum of the same start, on every
// instance; its running total must agree with the tour's recomputed one.
TEST_F(StrokeOrder, LkChainsOnlyImproveOnTheOrOptOptimumAndKeepTheirBookkeeping) {
  std::mt19937 rng(31);
  double sum_or = 0, sum_lk = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto strokes = random_strokes(rng, 60 + 20 * (trial % 10), 0.15);
    for (const MoveCost* cost : {static_cast<const MoveCost*>(&distance), static_cast<const MoveCost*>(&time_cost)}) {
      LocalSearchOptions ls;
      ls.time_limit_ms = 1e9;
      ls.kicks = false;
      Tour plain(strokes, Vec2(0, 0), greedy_steps(strokes, Vec2(0, 0)));
      const auto r_or = improve_tour(plain, *cost, ls);
      ls.lk_depth = 1 + trial % 6;
      Tour chained(strokes, Vec2(0, 0), greedy_steps(strokes, Vec2(0, 0)));
      const auto r_lk = improve_tour(chained, *cost, ls);
      check_permutation(chained.steps(), strokes);
      EXPECT_LE(r_lk.end_cost, r_or.end_cost + 1e-9) << "trial " << trial;
      EXPECT_NEAR(r_lk.end_cost, chained.total(*cost), 1e-6);
      if (cost == &distance) {
        sum_or += r_or.end_cost;
        sum_lk += r_lk.end_cost;
      }
    }
  }
  EXPECT_LT(sum_lk, sum_or * 0.995) << "the chains find gains the Or-opt optimum leaves";
}

// With kicks, the search keeps the best tour it met: its reported cost is the tour's, and an LK run
// with the same seed and kick count repeats exactly.
TEST_F(StrokeOrder, LkSearchWithKicksIsConsistentAndRepeatable) {
  std::mt19937 rng(32);
  const auto strokes = random_strokes(rng, 250, 0.2);
  OrderOptions o;
  o.time_limit_ms = 1e9;
  o.max_kicks = 200;
  o.lk_depth = 5;
  OrderStats sa, sb;
  const Plan a = order_strokes(strokes, Vec2(0, 0), distance, o, &sa);
  const Plan b = order_strokes(strokes, Vec2(0, 0), distance, o, &sb);
  EXPECT_NEAR(sa.pen_up_cost, Tour(a.strokes, Vec2(0, 0), a.steps).total(distance), 1e-6);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].stroke, b.steps[i].stroke);
    EXPECT_EQ(a.steps[i].reversed, b.steps[i].reversed);
  }
  EXPECT_LE(sa.bound, sa.pen_up_cost);
}

// The greedy-edge start names every non-empty stroke once (empty ones left out), in any mix of open,
// closed and coincident strokes, and on uniform random strokes it starts shorter than nearest-end.
TEST_F(StrokeOrder, GreedyEdgeStartVisitsEveryStrokeOnceAndStartsShorterThanNearestEnd) {
  std::mt19937 rng(33);
  double sum_ge = 0, sum_nn = 0;
  for (int trial = 0; trial < 40; ++trial) {
    auto strokes = random_strokes(rng, 1 + 25 * (trial % 12), 0.25);
    if (trial % 5 == 1) strokes.push_back(Stroke{});                        // an empty stroke is not drawn
    if (trial % 7 == 2 && !strokes.empty()) strokes.push_back(strokes[0]);  // a coincident copy
    const Vec2 home(trial % 3 == 0 ? 0.0 : 80.0, 0.0);
    const auto steps = greedy_edge_steps(strokes, home);
    std::vector<char> seen(strokes.size(), 0);
    std::size_t drawable = 0;
    for (const Stroke& st : strokes) drawable += st.points.empty() ? 0 : 1;
    ASSERT_EQ(steps.size(), drawable) << "trial " << trial;
    for (const PlanStep& st : steps) {
      ASSERT_LT(st.stroke, strokes.size());
      EXPECT_FALSE(seen[st.stroke]) << "stroke " << st.stroke << " twice";
      EXPECT_FALSE(strokes[st.stroke].points.empty());
      seen[st.stroke] = 1;
    }
    sum_ge += Tour(strokes, home, steps).total(distance);
    sum_nn += Tour(strokes, home, greedy_steps(strokes, home)).total(distance);
  }
  EXPECT_LT(sum_ge, sum_nn) << "greedy matching starts shorter than nearest-end on uniform strokes";
  EXPECT_TRUE(greedy_edge_steps({}, Vec2(0, 0)).empty());
  EXPECT_TRUE(greedy_edge_steps({Stroke{}, Stroke{}}, Vec2(0, 0)).empty());
}

// Segments laid end to end along a line, given shuffled and some reversed: the greedy-edge start links
// every finish to the next start at zero distance, so the only pen-up travel is from home and back.
TEST_F(StrokeOrder, GreedyEdgeStartChainsSegmentsLaidEndToEnd) {
  std::mt19937 rng(34);
  std::vector<Stroke> strokes;
  for (int i = 0; i < 50; ++i) {
    Stroke s;
    s.points = {Vec2(10 + 2 * i, 40), Vec2(12 + 2 * i, 40)};
    if (i % 3 == 0) std::reverse(s.points.begin(), s.points.end());
    strokes.push_back(s);
  }
  std::shuffle(strokes.begin(), strokes.end(), rng);
  const Vec2 home(0, 40);
  const auto steps = greedy_edge_steps(strokes, home);
  const double total = Tour(strokes, home, steps).total(distance);
  EXPECT_NEAR(total, 10.0 + 110.0, 1e-9) << "home to x=10, the chain, x=110 back home";
}

TEST_F(StrokeOrder, SameSeedAndKickBudgetGiveTheSameOrder) {
  std::mt19937 rng(25);
  const auto strokes = random_strokes(rng, 200);
  OrderOptions o;
  o.time_limit_ms = 1e9;
  o.max_kicks = 300;
  o.seed = 7;
  const Plan a = order_strokes(strokes, Vec2(0, 0), time_cost, o);
  const Plan b = order_strokes(strokes, Vec2(0, 0), time_cost, o);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].stroke, b.steps[i].stroke);
    EXPECT_EQ(a.steps[i].reversed, b.steps[i].reversed);
    EXPECT_EQ(a.steps[i].start_vertex, b.steps[i].start_vertex);
  }
}

TEST_F(StrokeOrder, TimeLimitIsHonoured) {
  std::mt19937 rng(26);
  const auto strokes = random_strokes(rng, 3000);
  OrderOptions o;
  o.compute_bound = false;
  // Baseline in the same process: construction alone (a zero budget), which is never cut short.
  // Under a sanitizer or on a loaded machine it may take longer than the budget by itself.
  o.time_limit_ms = 0;
  OrderStats construction;
  order_strokes(strokes, Vec2(0, 0), time_cost, o, &construction);
  o.time_limit_ms = 100;
  OrderStats s;
  order_strokes(strokes, Vec2(0, 0), time_cost, o, &s);
  EXPECT_TRUE(s.hit_time_limit) << "3000 strokes cannot reach the kick limit in 100 ms";
  // The budget covers the whole call: the search gets what construction left of it. The margin is wide
  // (ctest runs two suites at once on two cores, and the search checks its clock between moves): the
  // test is that the search stops at its budget, where reaching the kick limit takes seconds.
  EXPECT_LT(s.runtime_ms, std::max(o.time_limit_ms, 1.5 * construction.runtime_ms) + 250)
      << "construction alone took " << construction.runtime_ms << " ms";
}

TEST_F(StrokeOrder, TheSearchStopsOnItsOwnOnceKicksStall) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < 8; ++trial) {
    const int n = std::uniform_int_distribution<int>(20, 150)(rng);
    const auto strokes = random_strokes(rng, n);
    OrderOptions o;
    o.time_limit_ms = 600000;  // never reached: the stall ends the search
    o.compute_bound = false;
    o.stall_kicks_per_stroke = trial % 2 ? 1.0 : 3.0;
    OrderStats s;
    const Plan plan = order_strokes(strokes, Vec2(0, 0), time_cost, o, &s);
    check_permutation(plan.steps, plan.strokes);
    EXPECT_TRUE(s.stalled);
    EXPECT_FALSE(s.hit_time_limit);
    const long stall = std::max(kMinStallKicks, long(std::ceil(o.stall_kicks_per_stroke * n)));
    EXPECT_EQ(s.kicks - s.last_improving_kick, stall) << n << " strokes";
    // The same search again ends at the same kick with the same tour.
    OrderStats again;
    const Plan second = order_strokes(strokes, Vec2(0, 0), time_cost, o, &again);
    EXPECT_EQ(again.kicks, s.kicks);
    EXPECT_EQ(again.pen_up_cost, s.pen_up_cost);
    ASSERT_EQ(second.steps.size(), plan.steps.size());
    for (std::size_t k = 0; k < plan.steps.size(); ++k) EXPECT_EQ(second.steps[k].stroke, plan.steps[k].stroke);
  }
  // Without the stall stop, a kick budget is run to its end.
  const auto strokes = random_strokes(rng, 40);
  OrderOptions o;
  o.time_limit_ms = 600000;
  o.compute_bound = false;
  o.stall_kicks_per_stroke = 0;
  o.max_kicks = 3 * kMinStallKicks;
  OrderStats s;
  order_strokes(strokes, Vec2(0, 0), time_cost, o, &s);
  EXPECT_FALSE(s.stalled);
  EXPECT_EQ(s.kicks, o.max_kicks);
}

TEST_F(StrokeOrder, TheSearchReportsItsBudgetSpentAndStopsWhenTold) {
  std::mt19937 rng(28);
  const auto strokes = random_strokes(rng, 3000);
  OrderOptions o;
  o.compute_bound = false;
  o.stall_kicks_per_stroke = 0;
  o.time_limit_ms = 300;
  std::vector<std::pair<std::size_t, std::size_t>> heard;
  o.progress = [&](std::size_t done, std::size_t total) { heard.emplace_back(done, total); };
  order_strokes(strokes, Vec2(0, 0), time_cost, o);
  ASSERT_FALSE(heard.empty());
  for (std::size_t k = 0; k < heard.size(); ++k) {
    EXPECT_EQ(heard[k].second, 300u);
    EXPECT_LE(heard[k].first, 300u);
    if (k > 0) {
      EXPECT_GE(heard[k].first, heard[k - 1].first);
    }
  }
  o.progress = [](std::size_t, std::size_t) { throw std::runtime_error("stop"); };
  EXPECT_THROW(order_strokes(strokes, Vec2(0, 0), time_cost, o), std::runtime_error);
}

TEST_F(StrokeOrder, DegenerateInputsGiveValidOrdersAndNaNIsNamed) {
  const Vec2 home(0, 0);
  for (const auto& mode : order_mode_names()) {
    OrderOptions o;
    o.mode = parse_order_mode(mode);
    EXPECT_TRUE(order_strokes({}, home, time_cost, o).steps.empty());
    Stroke one;
    one.points = {{5, 5}, {6, 6}};
    EXPECT_EQ(order_strokes({one}, home, time_cost, o).steps.size(), 1u);
    std::vector<Stroke> same(30, one);  // duplicates
    Stroke dot;
    dot.points = {{3, 3}, {3, 3}};  // zero length
    same.push_back(dot);
    same.push_back(Stroke{});                   // no points at all
    std::vector<Stroke> at_one_point(25, dot);  // all strokes at one point
    for (const auto& set : {same, at_one_point}) {
      const Plan p = order_strokes(set, home, time_cost, o);
      check_permutation(p.steps, p.strokes);
    }
  }
  Stroke bad;
  bad.points = {{1, 1}, {std::nan(""), 2}};
  Stroke good;
  good.points = {{1, 1}, {2, 2}};
  try {
    order_strokes({good, bad}, home, time_cost, OrderOptions{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stroke 1"), std::string::npos);
  }
  EXPECT_THROW(validate_strokes({good}, std::make_pair(Vec2(0, 0), Vec2(1.5, 1.5))), std::invalid_argument);
  EXPECT_THROW(parse_order_mode("fastest"), std::invalid_argument);
}

TEST_F(StrokeOrder, MoveTimeMatchesItsClosedForm) {
  const double a = profile.motion.cartesian_accel_mm_s2.value, v = profile.motion.travel_speed_mm_s.value;
  EXPECT_NEAR(rest_to_rest_seconds(1.0, v, a), 2 * std::sqrt(1.0 / a), 1e-12);
  EXPECT_NEAR(rest_to_rest_seconds(100.0, v, a), 100.0 / v + v / a, 1e-12);
  const PenUpTimeCost cart_only(profile, false, false);
  EXPECT_NEAR(cart_only(Vec2(10, 10), Vec2(10, 110)), cart_only.lift_and_drop_seconds() + 100.0 / v + v / a, 1e-9);
  // Overlapped: the lift and drop hide under the sideways move once the pen is clear of the paper.
  const PenUpTimeCost overlapped(profile, false, true);
  const double t_clear = std::sqrt(2 * profile.pen_clearance_mm / a);
  EXPECT_NEAR(overlapped(Vec2(10, 10), Vec2(10, 110)), 2 * t_clear + 100.0 / v + v / a, 1e-9);
  EXPECT_NEAR(overlapped(Vec2(10, 10), Vec2(10, 10.5)), overlapped.lift_and_drop_seconds(), 1e-9);
  // A move along the arc around the base needs the base joint most: never faster than Cartesian.
  EXPECT_GE(time_cost(Vec2(0, 80), Vec2(160, 80)), overlapped(Vec2(0, 80), Vec2(160, 80)));
  std::mt19937 rng(27);
  std::uniform_real_distribution<double> u(0, 160);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p(u(rng), u(rng)), q(u(rng), u(rng));
    EXPECT_NEAR(time_cost(p, q), time_cost(q, p), 1e-9);
    EXPECT_LE(time_cost.lower_bound((p - q).norm()), time_cost(p, q) + 1e-12);
  }
}

// A cost that hides PenUpTimeCost's preparation, so the search runs on the unprepared cost.
class Unprepared final : public MoveCost {
 public:
  explicit Unprepared(const MoveCost& c) : c_(c) {}
  double operator()(const Vec2& a, const Vec2& b) const override { return c_(a, b); }
  double lower_bound(double d) const override { return c_.lower_bound(d); }

 private:
  const MoveCost& c_;
};

TEST_F(StrokeOrder, PreparedCostsEqualTheirCostBitForBit) {
  std::mt19937 rng(5);
  // Points on the paper and far off it (out of the arm's reach, where the joints add nothing).
  std::uniform_real_distribution<double> u(-40, 220), far(-2000, 2000);
  const PenUpTimeCost variants[] = {PenUpTimeCost(profile, true, true), PenUpTimeCost(profile, true, false),
                                    PenUpTimeCost(profile, false, true), PenUpTimeCost(profile, false, false)};
  for (const PenUpTimeCost& cost : variants) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 60; ++i) pts.push_back(i % 10 == 9 ? Vec2(far(rng), far(rng)) : Vec2(u(rng), u(rng)));
    pts.push_back(Vec2(-0.0, 0.0));
    const auto fast = cost.prepared(pts);
    ASSERT_TRUE(fast);
    const ScaledCost scaled(cost, 0.5);
    const auto fast_scaled = scaled.prepared(pts);
    ASSERT_TRUE(fast_scaled);
    std::vector<Vec2> probe = pts;
    for (int i = 0; i < 20; ++i) probe.push_back(Vec2(u(rng), u(rng)));  // not prepared
    probe.push_back(Vec2(0.0, -0.0));
    for (const Vec2& a : probe)
      for (const Vec2& b : probe) {
        ASSERT_EQ((*fast)(a, b), cost(a, b));
        ASSERT_EQ((*fast_scaled)(a, b), scaled(a, b));
      }
    EXPECT_EQ(fast->lower_bound(37.0), cost.lower_bound(37.0));
  }
  EXPECT_FALSE(distance.prepared({Vec2(1, 2)}));
}

TEST_F(StrokeOrder, PreparedCostGivesTheSameSearch) {
  std::mt19937 rng(8);
  const Unprepared slow(time_cost);
  for (int trial = 0; trial < 6; ++trial) {
    const auto strokes = random_strokes(rng, std::uniform_int_distribution<int>(12, 90)(rng));
    OrderOptions o;
    o.max_kicks = 150;
    o.time_limit_ms = 60000;
    OrderStats fast_stats, slow_stats;
    const Plan a = order_strokes(strokes, Vec2(0, 0), time_cost, o, &fast_stats);
    const Plan b = order_strokes(strokes, Vec2(0, 0), slow, o, &slow_stats);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
      EXPECT_EQ(a.steps[k].stroke, b.steps[k].stroke);
      EXPECT_EQ(a.steps[k].reversed, b.steps[k].reversed);
      EXPECT_EQ(a.steps[k].start_vertex, b.steps[k].start_vertex);
    }
    EXPECT_EQ(fast_stats.pen_up_cost, slow_stats.pen_up_cost);
    EXPECT_EQ(fast_stats.kicks, slow_stats.kicks);
  }
}

TEST(PointIndex, NearestAndKNearestMatchBruteForceWithRemovals) {
  std::mt19937 rng(28);
  std::uniform_real_distribution<double> u(0, 100);
  std::vector<Vec2> pts(500);
  for (auto& p : pts) p = Vec2(u(rng), u(rng));
  PointIndex index(pts);
  std::vector<bool> alive(pts.size(), true);
  for (int round = 0; round < 400; ++round) {
    const Vec2 q(u(rng), u(rng));
    std::vector<std::pair<double, int>> brute;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (alive[i]) brute.emplace_back((pts[i] - q).squaredNorm(), int(i));
    std::sort(brute.begin(), brute.end());
    const auto knn = index.k_nearest(q, 5);
    ASSERT_EQ(knn.size(), std::min<std::size_t>(5, brute.size()));
    for (std::size_t k = 0; k < knn.size(); ++k)
      EXPECT_DOUBLE_EQ((pts[std::size_t(knn[k])] - q).squaredNorm(), brute[k].first);
    const int gone = brute[std::size_t(round) % brute.size()].second;
    index.remove(gone);
    alive[std::size_t(gone)] = false;
  }
  EXPECT_EQ(index.size(), 100u);
}

}  // namespace
}  // namespace aisketch
