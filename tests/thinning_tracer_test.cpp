// The baseline extractor: hand-made shapes give the expected branches, and on random drawings the
// strokes redrawn at line width cover the ink and stay on it.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "planning/raster_input.hpp"
#include "planning/stroke_renderer.hpp"
#include "planning/thinning_tracer.hpp"
#include "tests/support/synthetic_sketches.hpp"

namespace aisketch {
namespace {

SketchRaster raster_of(const cv::Mat& drawing) {
  SketchRaster r;
  r.ink = ink_mask(drawing, 0.5);
  r.mm_per_px = 1.0;
  return r;
}

TEST(ThinningTracer, PlusSignIsTwoStraightTrailsOrFourPaperBranches) {
  cv::Mat img(101, 101, CV_8UC1, cv::Scalar(255));
  cv::line(img, {10, 50}, {90, 50}, cv::Scalar(0), 3);
  cv::line(img, {50, 10}, {50, 90}, cv::Scalar(0), 3);
  // Covered: the X is one node of degree 4, so two trails, each going straight through it.
  const auto trails = extract_strokes_by_thinning(raster_of(img));
  ASSERT_EQ(trails.size(), 2u);
  for (const auto& s : trails) {
    const Vec2 d = s.points.back() - s.points.front();
    EXPECT_GT(d.norm(), 70);
    EXPECT_LT(std::min(std::abs(d.x()), std::abs(d.y())), 5) << "a trail turned at the junction";
  }
  ThinningTracerOptions paper;
  paper.cover_trails = false;
  const auto strokes = extract_strokes_by_thinning(raster_of(img), paper);
  ASSERT_EQ(strokes.size(), 4u);
  for (const auto& s : strokes) {
    EXPECT_FALSE(s.closed);
    const bool touches_centre =
        (s.points.front() - Vec2(50.5, 50.5)).norm() < 3 || (s.points.back() - Vec2(50.5, 50.5)).norm() < 3;
    EXPECT_TRUE(touches_centre);
    EXPECT_GT(s.length(), 30);
  }
}

TEST(ThinningTracer, RingIsOneClosedStrokeAndDotIsOnePoint) {
  cv::Mat img(120, 120, CV_8UC1, cv::Scalar(255));
  cv::circle(img, {60, 60}, 40, cv::Scalar(0), 3);
  cv::circle(img, {8, 8}, 1, cv::Scalar(0), cv::FILLED);
  const auto strokes = extract_strokes_by_thinning(raster_of(img));
  ASSERT_EQ(strokes.size(), 2u);
  int rings = 0, dots = 0;
  for (const auto& s : strokes) {
    if (s.closed) {
      ++rings;
      EXPECT_NEAR(s.length(), 2 * 3.14159 * 40, 8.0);
    }
    if (s.points.size() == 1) ++dots;
  }
  EXPECT_EQ(rings, 1);
  EXPECT_EQ(dots, 1);
}

TEST(ThinningTracer, EmptyInkGivesNoStrokes) {
  EXPECT_TRUE(extract_strokes_by_thinning(raster_of(cv::Mat(50, 50, CV_8UC1, cv::Scalar(255)))).empty());
}

TEST(ThinningTracer, RandomDrawingsAreCoveredAndNotExceeded) {
  for (uint32_t seed = 1; seed <= 80; ++seed) {
    const auto d = testing::random_line_drawing(seed, {240, 200}, 12, 3);
    const SketchRaster r = raster_of(d.image);
    ThinningTracerOptions options;
    options.cover_trails = seed % 2 == 0;
    const auto strokes = extract_strokes_by_thinning(r, options);
    ASSERT_FALSE(strokes.empty());
    const cv::Mat redrawn = render_ink(strokes, RenderFrame{r.ink.size(), 1.0, {0, 0}}, 3.0);
    cv::Mat grown_redrawn, grown_ink;
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5});
    cv::dilate(redrawn, grown_redrawn, k);
    cv::dilate(r.ink, grown_ink, k);
    const double ink = cv::countNonZero(r.ink), drawn = cv::countNonZero(redrawn);
    const double recall = cv::countNonZero(r.ink & grown_redrawn) / ink;
    const double precision = cv::countNonZero(redrawn & grown_ink) / drawn;
    EXPECT_GT(recall, 0.97) << "seed " << seed;
    EXPECT_GT(precision, 0.97) << "seed " << seed;
    for (const auto& s : strokes)
      for (const auto& p : s.points) {
        EXPECT_GE(p.x(), 0);
        EXPECT_LE(p.x(), r.ink.cols);
        EXPECT_GE(p.y(), 0);
        EXPECT_LE(p.y(), r.ink.rows);
      }
  }
}

}  // namespace
}  // namespace aisketch
