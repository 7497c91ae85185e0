// The synthesis benchmark's measure: a sketch agrees fully with itself, still nearly fully after a
// random affine distortion it has to undo, and little with an unrelated drawing.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "tests/support/synthetic_sketches.hpp"
#include "vision/sketch_agreement.hpp"

namespace aisketch {
namespace {

cv::Mat face_drawing(int seed) {
  cv::Mat s(400, 320, CV_8UC1, cv::Scalar(255));
  cv::RNG rng{uint64_t(seed)};
  cv::ellipse(s, {160, 200}, {110, 150}, 0, 0, 360, cv::Scalar(0), 3);
  for (int i = 0; i < 14; ++i) {
    const cv::Point a(rng.uniform(60, 260), rng.uniform(60, 340));
    cv::line(s, a, a + cv::Point(rng.uniform(-60, 60), rng.uniform(-60, 60)), cv::Scalar(0), 2);
  }
  return s;
}

TEST(SketchAgreement, ASketchAgreesWithItself) {
  const cv::Mat s = face_drawing(1);
  const SketchAgreement a = compare_sketches(s, s, {cv::Matx23d(1, 0, 0, 0, 1, 0)});
  EXPECT_NEAR(a.f, 1.0, 1e-9);
  EXPECT_NEAR(a.ink_ours, a.ink_reference, 1e-9);
}

TEST(SketchAgreement, RandomAffineDistortionsAreRegisteredAway) {
  cv::RNG rng(5);
  for (int trial = 0; trial < 8; ++trial) {
    const cv::Mat ref = face_drawing(trial);
    const double scale = rng.uniform(0.85, 1.15), angle = rng.uniform(-6.0, 6.0);
    cv::Mat m = cv::getRotationMatrix2D({160, 200}, angle, scale);
    m.at<double>(0, 2) += rng.uniform(-15.0, 15.0), m.at<double>(1, 2) += rng.uniform(-15.0, 15.0);
    cv::Mat moved;
    cv::warpAffine(ref, moved, m, ref.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(255));
    const SketchAgreement unregistered = compare_sketches(moved, ref, {cv::Matx23d(1, 0, 0, 0, 1, 0)}, 3.0);
    EXPECT_GT(unregistered.f, 0.9) << "trial " << trial << ": registration did not recover the distortion";
    EXPECT_GT(unregistered.correlation, 0.8);
  }
}

TEST(SketchAgreement, UnrelatedDrawingsAgreeLittle) {
  cv::Mat a(400, 320, CV_8UC1, cv::Scalar(255)), b = a.clone();
  for (int x = 20; x < 320; x += 40) cv::line(a, {x, 0}, {x, 399}, cv::Scalar(0), 2);
  cv::circle(b, {160, 200}, 60, cv::Scalar(0), 2);
  EXPECT_LT(compare_sketches(a, b, {cv::Matx23d(1, 0, 0, 0, 1, 0)}).f, 0.3);
}

TEST(SketchAgreement, CentreLineTolerance) {
  cv::Mat a = cv::Mat::zeros(50, 50, CV_8UC1), b = a.clone();
  cv::line(a, {5, 10}, {45, 10}, cv::Scalar(255));
  cv::line(b, {5, 13}, {45, 13}, cv::Scalar(255));
  double f, p, r;
  centre_line_f(a, b, 3.0, &f, &p, &r);
  EXPECT_DOUBLE_EQ(f, 1.0);
  centre_line_f(a, b, 2.0, &f, &p, &r);
  EXPECT_DOUBLE_EQ(f, 0.0);
}

}  // namespace
}  // namespace aisketch
