// draw_photo_eyes (vision/photo_eyes.hpp): on synthetic photos with a dark iris at a known place, the
// filled iris lands on it and stays inside the eye's almond, synthesis's rings inside the eye are
// cleared and nothing away from the eye changes; closed, tiny and missing eyes keep their drawing.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "vision/photo_eyes.hpp"

namespace aisketch {
namespace {

// The first eye's six landmarks around (cx, cy): corners w apart, lids h apart at a third and two
// thirds of the width. Every other landmark is at the origin (so the second eye is not drawn).
FaceLandmarks eye_landmarks(double cx, double cy, double w, double h) {
  FaceLandmarks lm{};
  for (auto& p : lm.points) p = {0, 0};
  const double a = w / 2, t = w / 6;
  lm.points[36] = {cx - a, cy};
  lm.points[37] = {cx - t, cy - h / 2};
  lm.points[38] = {cx + t, cy - h / 2};
  lm.points[39] = {cx + a, cy};
  lm.points[40] = {cx + t, cy + h / 2};
  lm.points[41] = {cx - t, cy + h / 2};
  return lm;
}

cv::Mat eye_photo(cv::Size size, cv::Point iris, int r) {
  cv::Mat photo(size, CV_8UC3, cv::Scalar(205, 200, 210));
  cv::circle(photo, iris, r, cv::Scalar(40, 45, 50), -1);
  return photo;
}

TEST(PhotoEyes, TheIrisIsFilledWhereThePhotoHasItAndTheRingsAreCleared) {
  const FaceLandmarks lm = eye_landmarks(100, 60, 60, 24);
  const cv::Mat photo = eye_photo({200, 120}, {108, 60}, 12);
  cv::Mat sketch(120, 200, CV_8UC1, cv::Scalar(255));
  cv::circle(sketch, {100, 60}, 6, cv::Scalar(0), 1);  // a ring synthesis drew inside the eye
  cv::circle(sketch, {30, 100}, 8, cv::Scalar(0), 2);  // ink far away
  const cv::Mat before = sketch.clone();
  const auto eyes = draw_photo_eyes(sketch, photo, lm);
  ASSERT_TRUE(eyes[0].drawn);
  EXPECT_FALSE(eyes[1].drawn);
  EXPECT_NEAR(eyes[0].iris.x, 108, 2.5);
  EXPECT_NEAR(eyes[0].iris.y, 60, 2.5);
  EXPECT_EQ(sketch.at<uchar>(60, 108), 0) << "the iris is filled";
  EXPECT_EQ(sketch.at<uchar>(60, 84), 255) << "the ring left of the iris is cleared";
  EXPECT_EQ(sketch.at<uchar>(48, 100), 0) << "the upper lid is drawn";
  EXPECT_EQ(cv::countNonZero(sketch(cv::Rect(0, 80, 60, 40)) != before(cv::Rect(0, 80, 60, 40))), 0)
      << "nothing away from the eye changes";
}

TEST(PhotoEyes, ClosedTinyAndMissingEyesKeepTheirDrawing) {
  const cv::Mat photo = eye_photo({200, 120}, {100, 60}, 8);
  cv::Mat sketch(120, 200, CV_8UC1, cv::Scalar(255));
  cv::line(sketch, {70, 60}, {130, 60}, cv::Scalar(0), 2);
  const cv::Mat before = sketch.clone();
  for (const FaceLandmarks& lm : {eye_landmarks(100, 60, 60, 4), eye_landmarks(100, 60, 8, 4)}) {
    cv::Mat s = before.clone();
    const auto eyes = draw_photo_eyes(s, photo, lm);
    EXPECT_FALSE(eyes[0].drawn);
    EXPECT_EQ(cv::countNonZero(s != before), 0);
  }
  cv::Mat wrong(60, 60, CV_8UC1, cv::Scalar(255));
  EXPECT_FALSE(draw_photo_eyes(wrong, photo, eye_landmarks(30, 30, 30, 12))[0].drawn) << "size mismatch";
  cv::Mat empty;
  EXPECT_FALSE(draw_photo_eyes(empty, photo, eye_landmarks(100, 60, 60, 24))[0].drawn);
}

// Random eyes (size, opening, place, where the iris looks): the iris is found near the true one, its
// fill lies inside the almond's bounding box, and the sketch changes only near the eye.
TEST(PhotoEyes, RandomEyesFindTheirIrisAndChangeOnlyTheEye) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const double w = 24 + 60 * u(rng), h = w * (0.28 + 0.2 * u(rng));
    const double cx = 60 + 80 * u(rng), cy = 50 + 20 * u(rng);
    const int r = std::max(2, int(std::lround(0.21 * w)));
    const cv::Point iris(int(std::lround(cx + (u(rng) - 0.5) * 0.4 * w)), int(std::lround(cy)));
    const FaceLandmarks lm = eye_landmarks(cx, cy, w, h);
    const cv::Mat photo = eye_photo({200, 120}, iris, r);
    cv::Mat sketch(120, 200, CV_8UC1, cv::Scalar(255));
    for (int k = 0; k < 40; ++k)
      cv::circle(sketch, {int(rng() % 200), int(rng() % 120)}, 1 + int(rng() % 4), cv::Scalar(0), 1);
    const cv::Mat before = sketch.clone();
    const auto eyes = draw_photo_eyes(sketch, photo, lm);
    ASSERT_TRUE(eyes[0].drawn) << "trial " << trial;
    EXPECT_LE(cv::norm(eyes[0].iris - cv::Point2d(iris)), std::max(2.5, 0.08 * w)) << "trial " << trial;
    const int reach = int(std::ceil(0.14 * w + 0.5 * w / 14 + 3));
    const cv::Rect near(int(cx - w / 2) - reach, int(cy - h / 2) - reach, int(w) + 2 * reach, int(h) + 2 * reach);
    cv::Mat far = sketch != before;
    far(near & cv::Rect(0, 0, 200, 120)).setTo(0);
    EXPECT_EQ(cv::countNonZero(far), 0) << "trial " << trial << ": changes away from the eye";
  }
}

}  // namespace
}  // namespace aisketch
