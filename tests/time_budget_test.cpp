// fit_time_budget with synthetic probes (additive stroke times, with and without noise) on random
// instances: the essential strokes always stay, the kept others are the highest-scoring ones, the
// result fits whenever anything can, the input order is kept, and impossible budgets are refused
// naming the shortest time. stroke_ranks_from_parsing: which face classes rank how.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "apps/pipeline/stroke_ranks.hpp"
#include "apps/pipeline/time_budget.hpp"
#include "core/input_limits.hpp"
#include "kinematics/workcell.hpp"
#include "solvers/move_cost.hpp"
#include "solvers/optimal_timing.hpp"
#include "solvers/stroke_order.hpp"
#include "support/test_paths.hpp"
#include "vision/face_parsing.hpp"

namespace aisketch {
namespace {

// A horizontal line at height y (the tests use its index, to find it again); on the "arm" a stroke
// takes 0.1 s per mm plus a 0.5 s lift, summed by additive_time.
Stroke line(double y, double len) {
  Stroke s;
  s.points = {Vec2(0, y), Vec2(len, y)};
  return s;
}

double additive_time(const std::vector<Stroke>& strokes) {
  double t = 0;
  for (const Stroke& s : strokes) t += 0.1 * s.length() + 0.5;
  return t;
}

// fit_time_budget's probe: additive_time of the strokes it names, checking that they are named once
// each, in ascending order.
PlanTimeFn additive_probe(const std::vector<Stroke>& strokes) {
  return [&strokes](const std::vector<std::size_t>& which) {
    EXPECT_TRUE(std::is_sorted(which.begin(), which.end()));
    EXPECT_TRUE(std::adjacent_find(which.begin(), which.end()) == which.end());
    std::vector<Stroke> subset;
    for (const std::size_t i : which) subset.push_back(strokes.at(i));
    return additive_time(subset);
  };
}

TEST(TimeBudget, RandomInstancesKeepTheEssentialAndTheBestAndFit) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = std::uniform_int_distribution<int>(0, 60)(rng);
    std::vector<Stroke> strokes;
    std::vector<StrokeImportance> imp;
    for (int i = 0; i < n; ++i) {
      strokes.push_back(line(i, std::uniform_real_distribution<double>(0.5, 80)(rng)));
      StrokeImportance x;
      x.score = std::uniform_real_distribution<double>(0, 10)(rng);
      x.essential = std::bernoulli_distribution(0.15)(rng);
      imp.push_back(x);
    }
    std::vector<Stroke> essential;
    for (int i = 0; i < n; ++i)
      if (imp[std::size_t(i)].essential) essential.push_back(strokes[std::size_t(i)]);
    const double full = additive_time(strokes), shortest = additive_time(essential);
    const double budget = std::uniform_real_distribution<double>(0.2, std::max(1.0, full * 1.2))(rng);
    TimeBudgetReport r;
    std::vector<Stroke> kept;
    try {
      kept = fit_time_budget(strokes, imp, budget, additive_probe(strokes), &r);
    } catch (const LimitError& e) {
      // Refused only when the essential strokes alone are over, or (none being essential) each of the
      // most important strokes (kMaxOversizedStrokes of them, or all) alone is.
      const bool essentials_over = !essential.empty() && shortest > budget;
      std::vector<int> by_score(std::size_t(n), 0);
      std::iota(by_score.begin(), by_score.end(), 0);
      std::stable_sort(by_score.begin(), by_score.end(),
                       [&](int a, int b) { return imp[std::size_t(a)].score > imp[std::size_t(b)].score; });
      bool top_over = essential.empty() && n > 0;
      for (int k = 0; k < std::min(n, kMaxOversizedStrokes); ++k)
        top_over = top_over && additive_time({strokes[std::size_t(by_score[std::size_t(k)])]}) > budget;
      EXPECT_TRUE(essentials_over || top_over) << "trial " << trial << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("time budget"), std::string::npos);
      continue;
    }
    EXPECT_LE(additive_time(kept), budget + 1e-9) << "trial " << trial;
    EXPECT_EQ(r.strokes_kept, int(kept.size()));
    EXPECT_EQ(r.strokes_kept + r.strokes_dropped, n);
    if (full <= budget) {
      EXPECT_EQ(r.strokes_dropped, 0) << "trial " << trial;
    }
    // Kept strokes come in input order (their y is their index), every essential one among them.
    for (std::size_t k = 1; k < kept.size(); ++k) EXPECT_LT(kept[k - 1].points[0].y(), kept[k].points[0].y());
    std::vector<bool> is_kept(std::size_t(n), false);
    for (const Stroke& s : kept) is_kept[std::size_t(s.points[0].y())] = true;
    // The most important strokes that cannot fit beside the essential ones at all are passed over
    // (strokes_oversized of them, in score order); after them, the kept strokes are the most important
    // ones: no stroke is dropped before a less important one.
    auto oversized = [&](int i) {
      std::vector<Stroke> with = essential;
      with.push_back(strokes[std::size_t(i)]);
      return additive_time(with) > budget;
    };
    std::vector<int> rest;
    for (int i = 0; i < n; ++i) {
      if (imp[std::size_t(i)].essential) {
        EXPECT_TRUE(is_kept[std::size_t(i)]) << "trial " << trial << ": essential stroke " << i << " dropped";
      } else {
        rest.push_back(i);
      }
    }
    std::stable_sort(rest.begin(), rest.end(),
                     [&](int a, int b) { return imp[std::size_t(a)].score > imp[std::size_t(b)].score; });
    ASSERT_LE(r.strokes_oversized, std::min(int(rest.size()), kMaxOversizedStrokes));
    for (int k = 0; k < r.strokes_oversized; ++k) {
      EXPECT_FALSE(is_kept[std::size_t(rest[std::size_t(k)])]) << "trial " << trial;
      EXPECT_TRUE(oversized(rest[std::size_t(k)]))
          << "trial " << trial << ": stroke " << rest[std::size_t(k)] << " passed over but it fits";
    }
    bool dropping = false;
    for (std::size_t k = std::size_t(r.strokes_oversized); k < rest.size(); ++k) {
      const bool kept_k = is_kept[std::size_t(rest[k])];
      EXPECT_FALSE(dropping && kept_k) << "trial " << trial << ": a stroke was dropped before a less important one";
      dropping = dropping || !kept_k;
    }
    // As many as fit: one more (the next most important not passed over) would not.
    if (r.strokes_dropped > r.strokes_oversized) {
      int next = -1;
      for (std::size_t k = std::size_t(r.strokes_oversized); k < rest.size() && next < 0; ++k)
        if (!is_kept[std::size_t(rest[k])]) next = rest[k];
      ASSERT_GE(next, 0);
      std::vector<Stroke> more = kept;
      more.push_back(strokes[std::size_t(next)]);
      EXPECT_GT(additive_time(more), budget) << "trial " << trial;
    }
  }
}

TEST(TimeBudget, TheFacialFeaturesAloneOverTheBudgetAreRefusedWithTheShortestTime) {
  std::vector<Stroke> strokes = {line(0, 100), line(1, 10), line(2, 10)};
  std::vector<StrokeImportance> imp(3);
  imp[0].essential = true;
  try {
    fit_time_budget(strokes, imp, 5.0, additive_probe(strokes), nullptr);
    FAIL() << "a budget under the essential strokes' 10.5 s was accepted";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("10.5 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5.0 s"), std::string::npos) << e.what();
  }
  TimeBudgetReport r;
  const auto kept = fit_time_budget(strokes, imp, 12.0, additive_probe(strokes), &r);
  EXPECT_EQ(kept.size(), 2u);  // the essential line (10.5 s) and one short line (1.5 s)
  EXPECT_DOUBLE_EQ(r.shortest_s, 10.5);
  EXPECT_DOUBLE_EQ(r.full_s, 13.5);
  EXPECT_THROW(fit_time_budget(strokes, imp, 0.0, additive_probe(strokes), nullptr), std::invalid_argument);
  EXPECT_THROW(fit_time_budget(strokes, {}, 10.0, additive_probe(strokes), nullptr), std::invalid_argument);
}

// The paper's d30 sketch: its most important stroke, a fill, alone takes far longer than the budget.
// It is passed over, and the strokes after it are kept as they fit; the report counts it.
TEST(TimeBudget, AStrokeTooLongForTheWholeBudgetDoesNotBlockTheRest) {
  std::vector<Stroke> strokes = {line(0, 2000), line(1, 50), line(2, 40), line(3, 30)};
  std::vector<StrokeImportance> imp(4);
  imp[0].score = 100, imp[1].score = 3, imp[2].score = 2, imp[3].score = 1;
  TimeBudgetReport r;
  const std::vector<Stroke> kept =
      fit_time_budget(strokes, imp, 10.0, additive_probe(strokes), &r);  // 5.5 + 4.5 s fit, not 3.5 more
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].points[0].y(), 1);
  EXPECT_EQ(kept[1].points[0].y(), 2);
  EXPECT_EQ(r.strokes_oversized, 1);
  EXPECT_EQ(r.strokes_dropped, 2);
  // Every stroke too long alone: refused, naming the most important one's time.
  try {
    fit_time_budget(strokes, imp, 3.0, additive_probe(strokes), &r);
    FAIL() << "a budget no stroke fits was accepted";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("leaves nothing to draw: the most important stroke alone takes 200.5 s"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("as do the 3 next"), std::string::npos) << e.what();
  }
}

TEST(TimeBudget, NoisyProbesStillGiveAFittingSet) {
  std::mt19937 rng(32);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Stroke> strokes;
    for (int i = 0; i < 40; ++i) strokes.push_back(line(i, std::uniform_real_distribution<double>(1, 50)(rng)));
    std::vector<StrokeImportance> imp(40);
    for (auto& x : imp) x.score = std::uniform_real_distribution<double>(0, 1)(rng);
    // A probe that is not monotone: ±5% noise on top of the additive time (the order search's luck).
    std::uniform_real_distribution<double> noise(0.95, 1.05);
    std::vector<double> seen;
    const PlanTimeFn additive = additive_probe(strokes);
    const auto probe = [&](const std::vector<std::size_t>& which) {
      const double t = additive(which) * noise(rng);
      seen.push_back(t);
      return t;
    };
    const double budget = std::uniform_real_distribution<double>(5, 80)(rng);
    TimeBudgetReport r;
    fit_time_budget(strokes, imp, budget, probe, &r);
    EXPECT_EQ(r.probes, int(seen.size()));
    EXPECT_LE(r.probes, 2 + 7) << "a binary search over 40 strokes";
  }
}

// Random polylines on the v4 paper (u, v in mm from its corner), some of them closed.
std::vector<Stroke> random_paper_strokes(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> at(10, 150), step(-12, 12);
  std::vector<Stroke> out;
  for (int i = 0; i < n; ++i) {
    Stroke s;
    Vec2 p(at(rng), at(rng));
    const int m = std::uniform_int_distribution<int>(2, 9)(rng);
    for (int k = 0; k < m; ++k) {
      s.points.push_back(p);
      p = Vec2(std::clamp(p.x() + step(rng), 1.0, 159.0), std::clamp(p.y() + step(rng), 1.0, 159.0));
    }
    s.closed = m > 3 && std::bernoulli_distribution(0.2)(rng);
    out.push_back(s);
  }
  return out;
}

TEST(TimeBudget, StrokeDrawSecondsSplitTheDrawingAndAddUpToWholePlans) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const Workcell cell(profile);
  const PenUpTimeCost cost(profile, true, true);
  OrderOptions greedy;
  greedy.mode = OrderMode::Greedy;
  greedy.compute_bound = false;
  std::mt19937 rng(33);
  for (int trial = 0; trial < 12; ++trial) {
    const std::vector<Stroke> strokes = random_paper_strokes(rng, std::uniform_int_distribution<int>(1, 25)(rng));
    OrderStats whole_stats;
    const Plan whole = order_strokes(strokes, cell.home_on_paper(), cost, greedy, &whole_stats);
    const Trajectory t = time_plan_optimal(whole, profile);
    const AdditiveTime additive = additive_time_of(whole, t, whole_stats.pen_up_cost);
    ASSERT_TRUE(additive.valid());
    std::vector<std::size_t> all(strokes.size());
    std::iota(all.begin(), all.end(), std::size_t(0));
    EXPECT_NEAR(additive.seconds(all, whole_stats.pen_up_cost), t.duration(), 1e-6)
        << "the whole plan, by construction";
    const std::vector<double> draw_s = stroke_draw_seconds(whole, t);
    ASSERT_EQ(draw_s.size(), strokes.size()) << "trial " << trial;
    double sum = 0;
    for (const double d : draw_s) {
      EXPECT_GT(d, 0.0);
      sum += d;
    }
    EXPECT_NEAR(sum, t.phase_times().draw, 1e-9) << "trial " << trial;
    // A subset's whole plan takes its strokes' drawing times plus its pen-up moves' cost.
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < strokes.size(); ++i)
      if (std::bernoulli_distribution(0.5)(rng)) which.push_back(i);
    if (which.empty()) which.push_back(0);
    std::vector<Stroke> subset;
    for (const std::size_t i : which) subset.push_back(strokes[i]);
    OrderStats stats;
    const Plan part = order_strokes(subset, cell.home_on_paper(), cost, greedy, &stats);
    const double estimate = additive.seconds(which, stats.pen_up_cost);
    const double real = time_plan_optimal(part, profile).duration();
    EXPECT_NEAR(estimate, real, 0.05 * real + 0.1)
        << "trial " << trial << ": " << which.size() << " of " << strokes.size() << " strokes";
  }
  // Dots (one point, or a point repeated) draw nothing: they take no drawing time, the others theirs.
  std::vector<Stroke> with_dots = random_paper_strokes(rng, 5);
  Stroke dot, repeated;
  dot.points = {Vec2(80, 80)};
  repeated.points = {Vec2(40, 120), Vec2(40, 120)};
  with_dots.insert(with_dots.begin() + 2, dot);
  with_dots.push_back(repeated);
  const Plan p = order_strokes(with_dots, cell.home_on_paper(), cost, greedy);
  const Trajectory tp = time_plan_optimal(p, profile);
  const std::vector<double> split = stroke_draw_seconds(p, tp);
  ASSERT_EQ(split.size(), with_dots.size());
  EXPECT_EQ(split[2], 0.0);
  EXPECT_EQ(split.back(), 0.0);
  EXPECT_NEAR(std::accumulate(split.begin(), split.end(), 0.0), tp.phase_times().draw, 1e-9);
}

TEST(StrokeRanks, FaceClassesRankAsDocumented) {
  cv::Mat classes(40, 40, CV_8UC1, cv::Scalar(kBackground));
  classes(cv::Rect(0, 0, 40, 20)).setTo(kHair);
  classes(cv::Rect(10, 20, 20, 15)).setTo(kSkin);
  classes(cv::Rect(15, 25, 4, 2)).setTo(kFirstEye);
  classes(cv::Rect(0, 35, 40, 5)).setTo(kCloth);
  const cv::Mat r = stroke_ranks_from_parsing(classes, classes.size(), 3, 2);
  EXPECT_EQ(r.at<uint8_t>(26, 16), uint8_t(StrokeRank::Feature));
  EXPECT_EQ(r.at<uint8_t>(28, 16), uint8_t(StrokeRank::Feature)) << "2 px below the eye: its lid's line";
  EXPECT_EQ(r.at<uint8_t>(25, 20), uint8_t(StrokeRank::Feature)) << "2 px beside the eye";
  EXPECT_EQ(r.at<uint8_t>(29, 16), uint8_t(StrokeRank::Contour)) << "3 px below the eye";
  EXPECT_EQ(r.at<uint8_t>(30, 20), uint8_t(StrokeRank::Contour));
  EXPECT_EQ(r.at<uint8_t>(5, 20), uint8_t(StrokeRank::Texture)) << "deep inside the hair";
  EXPECT_EQ(r.at<uint8_t>(19, 2), uint8_t(StrokeRank::Outline)) << "the hair's edge";
  EXPECT_EQ(r.at<uint8_t>(30, 2), uint8_t(StrokeRank::Background));
  const cv::Mat none = stroke_ranks_from_parsing(classes, classes.size(), 3, 0);
  EXPECT_EQ(none.at<uint8_t>(28, 16), uint8_t(StrokeRank::Contour)) << "no feature band";
  const cv::Mat big = stroke_ranks_from_parsing(classes, {80, 80}, 3, 2);
  EXPECT_EQ(big.size(), cv::Size(80, 80));
  EXPECT_EQ(big.at<uint8_t>(52, 33), uint8_t(StrokeRank::Feature));
  // Every rank is one of the documented values, and the band only ever raises a pixel to Feature.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    cv::Mat random_classes(30, 30, CV_8UC1);
    cv::randu(random_classes, 0, kFaceClassCount);
    const int band = std::uniform_int_distribution<int>(0, 4)(rng);
    const cv::Mat banded = stroke_ranks_from_parsing(random_classes, random_classes.size(), 2, band);
    const cv::Mat plain = stroke_ranks_from_parsing(random_classes, random_classes.size(), 2, 0);
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 30; ++x) {
        const uint8_t b = banded.at<uint8_t>(y, x), p = plain.at<uint8_t>(y, x);
        ASSERT_LT(int(b), kStrokeRankCount);
        ASSERT_TRUE(b == p || b == uint8_t(StrokeRank::Feature)) << "trial " << trial;
      }
  }
  EXPECT_TRUE(stroke_ranks_from_parsing(cv::Mat(), {80, 80}).empty());
}

}  // namespace
}  // namespace aisketch
