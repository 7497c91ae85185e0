// stroke_importance: the rank under most of a stroke, facial features essential, and scores that grow
// with length and rank and fall with distance from the drawing's centre, on random strokes.
#include <gtest/gtest.h>

#include <random>

#include "planning/stroke_importance.hpp"

namespace aisketch {
namespace {

Stroke segment(Vec2 a, Vec2 b) {
  Stroke s;
  s.points = {a, b};
  return s;
}

TEST(StrokeImportance, TheRankUnderMostOfAStrokeDecidesAndFeaturesAreEssential) {
  SketchRaster frame;
  frame.ink = cv::Mat::zeros(100, 100, CV_8UC1);
  frame.mm_per_px = 1.0;
  cv::Mat ranks(100, 100, CV_8UC1, cv::Scalar(uint8_t(StrokeRank::Texture)));
  ranks(cv::Rect(0, 40, 100, 20)).setTo(uint8_t(StrokeRank::Feature));
  const std::vector<Stroke> strokes = {segment({10, 50}, {90, 50}), segment({10, 10}, {90, 10}),
                                       segment({50, 5}, {50, 45}), segment({200, 200}, {210, 200})};
  const auto imp = stroke_importance(strokes, frame, ranks);
  EXPECT_EQ(imp[0].rank, StrokeRank::Feature);
  EXPECT_TRUE(imp[0].essential);
  EXPECT_EQ(imp[1].rank, StrokeRank::Texture);
  EXPECT_FALSE(imp[1].essential);
  EXPECT_EQ(imp[2].rank, StrokeRank::Texture) << "35 of its 40 mm lie on texture";
  EXPECT_EQ(imp[3].rank, StrokeRank::Unknown) << "off the map";
  for (const auto& x : stroke_importance(strokes)) EXPECT_EQ(x.rank, StrokeRank::Unknown);
  for (const auto& x : stroke_importance(strokes, frame, cv::Mat())) EXPECT_FALSE(x.essential);
}

TEST(StrokeImportance, ScoresGrowWithLengthAndRankAndFallAwayFromTheCentre) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0, 100);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Stroke> strokes;
    for (int k = std::uniform_int_distribution<int>(2, 30)(rng); k > 0; --k)
      strokes.push_back(segment({u(rng), u(rng)}, {u(rng), u(rng)}));
    const auto imp = stroke_importance(strokes);
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      EXPECT_GE(imp[i].score, 0.5 * strokes[i].length() - 1e-9) << "centrality is at least 1/2";
      EXPECT_LE(imp[i].score, strokes[i].length() + 1e-9);
    }
    // The same stroke, twice as long around its own middle, scores more.
    std::vector<Stroke> longer = strokes;
    const Vec2 a = longer[0].points[0], b = longer[0].points[1], m = (a + b) / 2;
    longer[0].points = {m + (a - m) * 2.0, m + (b - m) * 2.0};
    const auto imp2 = stroke_importance(longer);
    if (strokes[0].length() > 1e-6) {
      EXPECT_GT(imp2[0].score, imp[0].score * 1.2) << "trial " << trial;
    }
  }
  // A stroke at the centre against the same stroke at the edge.
  const std::vector<Stroke> pair = {segment({49, 50}, {51, 50}), segment({0, 50}, {2, 50}),
                                    segment({98, 50}, {100, 50})};
  const auto imp = stroke_importance(pair);
  EXPECT_GT(imp[0].score, imp[1].score);
  // Higher ranks score more at the same length and place.
  SketchRaster frame;
  frame.ink = cv::Mat::zeros(10, 10, CV_8UC1);
  for (int r = 1; r < 4; ++r) {
    const auto low = stroke_importance({segment({1, 1}, {8, 1})}, frame, cv::Mat(10, 10, CV_8UC1, cv::Scalar(r)));
    const auto high = stroke_importance({segment({1, 1}, {8, 1})}, frame, cv::Mat(10, 10, CV_8UC1, cv::Scalar(r + 1)));
    EXPECT_GT(high[0].score, low[0].score) << "rank " << r;
  }
}

}  // namespace
}  // namespace aisketch
