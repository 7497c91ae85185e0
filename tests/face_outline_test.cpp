// Closing the face outline: the jaw contour snaps to the photo's edge from landmarks placed off it,
// is drawn where the sketch leaves it open and nowhere it is drawn already, stays off the hair, and
// after one closing a second finds nothing left open (random faces as well as hand-made ones).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "vision/face_outline.hpp"
#include "vision/face_parsing.hpp"

namespace aisketch {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A light face (an ellipse) on a dark ground, `shade` darker on its right half (the shadow side).
struct SyntheticFace {
  cv::Mat photo;
  cv::Point2d centre;
  double ax, ay;
  FaceLandmarks landmarks;
};

// The jaw's 17 landmarks on the ellipse's lower half, `inset` px inside its edge; the nose tip at the
// centre.
SyntheticFace make_face(cv::Size size, cv::Point2d c, double ax, double ay, double inset, int shade) {
  SyntheticFace f{cv::Mat(size, CV_8UC3, cv::Scalar(40, 40, 40)), c, ax, ay, {}};
  cv::ellipse(f.photo, cv::Point(int(c.x), int(c.y)), cv::Size(int(ax), int(ay)), 0, 0, 360, cv::Scalar(200, 200, 200),
              cv::FILLED, cv::LINE_AA);
  if (shade > 0) {
    cv::Mat right = f.photo(cv::Rect(int(c.x), 0, size.width - int(c.x), size.height));
    right -= cv::Scalar(shade, shade, shade);
  }
  for (int k = 0; k <= 16; ++k) {
    const double t = kPi * double(k) / 16.0;  // from the left side (k = 0) under the chin to the right
    f.landmarks.points[std::size_t(k)] = {c.x - (ax - inset) * std::cos(t), c.y + (ay - inset) * std::sin(t)};
  }
  f.landmarks.points[30] = c;
  return f;
}

double distance_to_ellipse(cv::Point2d p, const SyntheticFace& f) {
  // Radial distance: good enough for ellipses this round.
  const cv::Point2d d = p - f.centre;
  const double r = std::hypot(d.x / f.ax, d.y / f.ay);
  return std::abs(r - 1.0) * std::hypot(d.x, d.y) / std::max(r, 1e-9);
}

TEST(FaceOutline, TheJawSnapsToThePhotosEdgeFromLandmarksPlacedInsideIt) {
  const SyntheticFace f = make_face({512, 512}, {256, 230}, 150, 190, 9, 0);
  const auto contour = snapped_jaw(f.photo, f.landmarks);
  ASSERT_GT(contour.size(), 100u);
  std::vector<double> d;
  for (const auto& p : contour) d.push_back(distance_to_ellipse(p, f));
  std::sort(d.begin(), d.end());
  EXPECT_LT(d[d.size() / 2], 1.5) << "the landmarks were 9 px inside the edge";
  EXPECT_LT(d[d.size() * 9 / 10], 3.0);
}

TEST(FaceOutline, ABlankSketchGetsTheWholeJawAndADrawnOneNothing) {
  const SyntheticFace f = make_face({512, 512}, {256, 230}, 150, 190, 6, 60);
  cv::Mat blank(512, 512, CV_8UC1, cv::Scalar(255));
  OutlineOptions wide;  // the jaw from landmark 1 to 15, whatever the default span
  wide.first_landmark = 1;
  wide.last_landmark = 15;
  const OutlineClosing first = close_face_outline(blank, f.photo, cv::Mat(), f.landmarks, wide);
  EXPECT_EQ(first.gaps, 1);
  EXPECT_DOUBLE_EQ(first.covered_share, 0.0);
  EXPECT_GT(first.drawn_px, 420.0) << "landmarks 1 to 15 of the half ellipse: about 470 px";
  EXPECT_GT(cv::countNonZero(blank < 128), 1000);
  cv::Mat again = blank.clone();
  const OutlineClosing second = close_face_outline(again, f.photo, cv::Mat(), f.landmarks, wide);
  EXPECT_EQ(second.gaps, 0);
  EXPECT_DOUBLE_EQ(second.covered_share, 1.0);
  EXPECT_EQ(cv::countNonZero(again != blank), 0) << "nothing drawn twice";
}

TEST(FaceOutline, OnlyTheOpenSideIsDrawnAndHairIsLeftAlone) {
  const SyntheticFace f = make_face({512, 512}, {256, 230}, 150, 190, 6, 60);
  // The sketch has the left half of the jaw (the lit side), as synthesis would.
  cv::Mat sketch(512, 512, CV_8UC1, cv::Scalar(255));
  cv::ellipse(sketch, cv::Point(256, 230), cv::Size(150, 190), 0, 90, 180, cv::Scalar(0), 3);
  cv::Mat before = sketch.clone();
  const OutlineClosing r = close_face_outline(sketch, f.photo, cv::Mat(), f.landmarks);
  EXPECT_EQ(r.gaps, 1);
  EXPECT_NEAR(r.covered_share, 0.5, 0.12);
  // New ink only right of the chin (plus the joint).
  cv::Mat added = (sketch < 128) & (before >= 128);
  EXPECT_EQ(cv::countNonZero(added(cv::Rect(0, 0, 246, 512))), 0);
  EXPECT_GT(cv::countNonZero(added(cv::Rect(256, 0, 256, 512))), 500);

  // The parsing puts hair over the right cheek: the outline is not drawn there.
  cv::Mat classes(512, 512, CV_8UC1, cv::Scalar(kSkin));
  classes(cv::Rect(330, 0, 182, 512)).setTo(kHair);
  cv::Mat with_hair = before.clone();
  close_face_outline(with_hair, f.photo, classes, f.landmarks);
  cv::Mat added_hair = (with_hair < 128) & (before >= 128);
  EXPECT_EQ(cv::countNonZero(added_hair(cv::Rect(336, 0, 176, 512))), 0);
  EXPECT_GT(cv::countNonZero(added_hair(cv::Rect(256, 0, 70, 512))), 100);
}

TEST(FaceOutline, OnRandomFacesOneClosingLeavesNothingOpen) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Size size(int(300 + 300 * u(rng)), int(300 + 300 * u(rng)));
    const double ax = size.width * (0.2 + 0.1 * u(rng)), ay = size.height * (0.25 + 0.1 * u(rng));
    const cv::Point2d c(size.width * (0.45 + 0.1 * u(rng)), size.height * (0.4 + 0.1 * u(rng)));
    const SyntheticFace f = make_face(size, c, ax, ay, 12 * u(rng) - 4, int(120 * u(rng)));
    cv::Mat sketch(size, CV_8UC1, cv::Scalar(255));
    // Random pieces of outline already drawn.
    for (int k = 0; k < 3; ++k) {
      const double a0 = 180 * u(rng);
      cv::ellipse(sketch, cv::Point(int(c.x), int(c.y)), cv::Size(int(ax), int(ay)), 0, a0, a0 + 40 * u(rng),
                  cv::Scalar(0), 3);
    }
    const auto contour = snapped_jaw(f.photo, f.landmarks);
    const double band = 0.05 * cv::norm(f.landmarks.points[16] - f.landmarks.points[0]) + 1.5;
    for (std::size_t i = 0; i < contour.size(); ++i)
      ASSERT_LT(distance_to_ellipse(contour[i], f), band + 12) << "trial " << trial;
    const OutlineClosing first = close_face_outline(sketch, f.photo, cv::Mat(), f.landmarks);
    EXPECT_GE(first.covered_share, 0.0);
    EXPECT_LE(first.covered_share, 1.0);
    const OutlineClosing second = close_face_outline(sketch, f.photo, cv::Mat(), f.landmarks);
    EXPECT_EQ(second.gaps, 0) << "trial " << trial;
  }
}

TEST(FaceOutline, DegenerateInputsDrawNothing) {
  FaceLandmarks lm;  // every landmark at the origin
  cv::Mat sketch(64, 64, CV_8UC1, cv::Scalar(255));
  cv::Mat photo(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  const OutlineClosing r = close_face_outline(sketch, photo, cv::Mat(), lm);
  EXPECT_EQ(r.gaps, 0);
  EXPECT_EQ(cv::countNonZero(sketch < 128), 0);
  EXPECT_TRUE(snapped_jaw(cv::Mat(), lm).empty());
}

}  // namespace
}  // namespace aisketch
