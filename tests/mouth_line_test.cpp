// draw_mouth_line (vision/mouth_line.hpp): a closed mouth's band outline becomes one line along the
// landmarks, and nothing beyond the band changes; an open or tiny mouth keeps its drawing.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "vision/mouth_line.hpp"

namespace aisketch {
namespace {

// Mouth landmarks (48–67) of a mouth `w` wide around (cx, cy) whose inner lips are `gap` apart.
FaceLandmarks mouth_landmarks(double cx, double cy, double w, double gap) {
  FaceLandmarks lm{};
  for (auto& p : lm.points) p = {0, 0};
  const double a = w / 2;
  lm.points[48] = {cx - a, cy};
  lm.points[54] = {cx + a, cy};
  lm.points[60] = {cx - 0.9 * a, cy};
  lm.points[64] = {cx + 0.9 * a, cy};
  const double xs[3] = {cx - a / 3, cx, cx + a / 3};
  for (int k = 0; k < 3; ++k) {
    lm.points[std::size_t(61 + k)] = {xs[k], cy - gap / 2};
    lm.points[std::size_t(67 - k)] = {xs[k], cy + gap / 2};
  }
  return lm;
}

TEST(MouthLine, ABandsOutlineBecomesOneLine) {
  cv::Mat sketch(120, 200, CV_8UC1, cv::Scalar(255));
  cv::rectangle(sketch, cv::Rect(62, 57, 76, 7), cv::Scalar(0), 1);  // the band's outline, 6 px tall
  cv::line(sketch, {80, 85}, {120, 85}, cv::Scalar(0), 2);           // the lower lip's edge, kept
  const cv::Mat before = sketch.clone();
  ASSERT_TRUE(draw_mouth_line(sketch, mouth_landmarks(100, 60, 76, 1)));
  EXPECT_EQ(sketch.at<uchar>(60, 100), 0) << "the line is drawn through the band's middle";
  EXPECT_EQ(sketch.at<uchar>(57, 100), 255) << "the band's upper edge is cleared";
  EXPECT_EQ(sketch.at<uchar>(63, 100), 255) << "and its lower edge";
  EXPECT_EQ(cv::countNonZero(sketch(cv::Rect(0, 80, 200, 40)) != before(cv::Rect(0, 80, 200, 40))), 0);
}

TEST(MouthLine, OpenTinyAndBadInputsKeepTheDrawing) {
  cv::Mat sketch(120, 200, CV_8UC1, cv::Scalar(255));
  cv::rectangle(sketch, cv::Rect(62, 50, 76, 20), cv::Scalar(0), 1);
  const cv::Mat before = sketch.clone();
  EXPECT_FALSE(draw_mouth_line(sketch, mouth_landmarks(100, 60, 76, 20))) << "open";
  EXPECT_FALSE(draw_mouth_line(sketch, mouth_landmarks(100, 60, 10, 0))) << "tiny";
  EXPECT_EQ(cv::countNonZero(sketch != before), 0);
  cv::Mat colour(120, 200, CV_8UC3, cv::Scalar::all(255)), empty;
  EXPECT_FALSE(draw_mouth_line(colour, mouth_landmarks(100, 60, 76, 1)));
  EXPECT_FALSE(draw_mouth_line(empty, mouth_landmarks(100, 60, 76, 1)));
}

// Random closed mouths and random ink: changes stay within the band (plus the line's own width) of
// the corner-to-corner curve, and the mouth's middle is inked.
TEST(MouthLine, RandomMouthsChangeOnlyTheirBand) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double w = 20 + 120 * u(rng), cx = 70 + 60 * u(rng), cy = 40 + 40 * u(rng), gap = 0.08 * w * u(rng);
    cv::Mat sketch(120, 200, CV_8UC1, cv::Scalar(255));
    for (int k = 0; k < 60; ++k)
      cv::circle(sketch, {int(rng() % 200), int(rng() % 120)}, 1 + int(rng() % 4), cv::Scalar(0), 1);
    const cv::Mat before = sketch.clone();
    ASSERT_TRUE(draw_mouth_line(sketch, mouth_landmarks(cx, cy, w, gap))) << "trial " << trial;
    EXPECT_EQ(sketch.at<uchar>(int(std::lround(cy)), int(std::lround(cx))), 0) << "trial " << trial;
    const int reach = int(std::ceil(0.075 * w)) + 2;
    cv::Mat changed = sketch != before;
    changed(
        cv::Rect(int(cx - w / 2) - reach, int(cy - gap / 2) - reach, int(w) + 2 * reach + 1, int(gap) + 2 * reach + 1) &
        cv::Rect(0, 0, 200, 120))
        .setTo(0);
    EXPECT_EQ(cv::countNonZero(changed), 0) << "trial " << trial;
  }
}

}  // namespace
}  // namespace aisketch
