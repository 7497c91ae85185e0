// Brows taken from the photo (vision/photo_brows.hpp): found where the band holds a dark brow on
// lighter skin, refused where it does not, and pasted filled rather than thinned.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "vision/face_parsing.hpp"
#include "vision/photo_brows.hpp"

namespace aisketch {
namespace {

// A 200 × 120 face crop: skin of gray `skin`, one brow band (first brow) from x 40 to 120 around
// y 50, and the brow's landmarks 17–21 along the band's upper middle; the second brow's landmarks
// are placed too, with no band.
struct Scene {
  cv::Mat photo, classes;
  FaceLandmarks lm;
  cv::Rect band{40, 38, 80, 26};
};

Scene scene(int skin) {
  Scene s;
  s.photo = cv::Mat(120, 200, CV_8UC3, cv::Scalar(skin, skin, skin));
  s.classes = cv::Mat(120, 200, CV_8UC1, cv::Scalar(kSkin));
  s.classes(s.band).setTo(kFirstBrow);
  for (int k = 0; k < 5; ++k) {
    s.lm.points[std::size_t(17 + k)] = {45.0 + 17.5 * k, 47.0};
    s.lm.points[std::size_t(22 + k)] = {140.0 + 10 * k, 47.0};
  }
  return s;
}

// The brow drawn into the photo: a band `thick` px tall under the landmark line, of gray `gray`.
cv::Mat draw_brow(Scene& s, int x0, int x1, int top, int thick, int gray) {
  cv::Mat truth = cv::Mat::zeros(s.photo.size(), CV_8UC1);
  cv::rectangle(truth, cv::Rect(x0, top, x1 - x0, thick), cv::Scalar(255), cv::FILLED);
  s.photo.setTo(cv::Scalar(gray, gray, gray), truth);
  return truth;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  const int u = cv::countNonZero(a | b);
  return u == 0 ? 1.0 : double(cv::countNonZero(a & b)) / u;
}

cv::Mat found_ink(const LocalSketch& brow, cv::Size size) {
  cv::Mat ink = cv::Mat::zeros(size, CV_8UC1);
  ink(brow.region).setTo(255, brow.sketch == 0);
  return ink;
}

TEST(PhotoBrows, ADarkBrowOnLighterSkinIsFoundFilled) {
  Scene s = scene(200);
  const cv::Mat truth = draw_brow(s, 48, 112, 44, 9, 60);
  const auto brows = photo_brows(s.photo, s.classes, s.lm);
  ASSERT_TRUE(brows[0].has_value());
  EXPECT_FALSE(brows[1].has_value());  // no band: nothing to look in
  EXPECT_TRUE(brows[0]->filled);
  EXPECT_EQ(brows[0]->region, s.band);
  const cv::Mat ink = found_ink(*brows[0], s.photo.size());
  EXPECT_GT(iou(ink, truth), 0.8);
  EXPECT_EQ(cv::countNonZero(ink & ~(s.classes == kFirstBrow)), 0) << "only inside the band";
}

TEST(PhotoBrows, NoBrowWithoutContrastOrWhenTheBandIsAllDark) {
  Scene faint = scene(200);
  draw_brow(faint, 48, 112, 44, 9, 190);  // ten gray levels: no brow to speak of
  EXPECT_FALSE(photo_brows(faint.photo, faint.classes, faint.lm)[0].has_value());
  Scene hair = scene(200);
  hair.photo(hair.band).setTo(cv::Scalar(40, 40, 40));  // bangs over the whole band
  hair.photo(cv::Rect(40, 38, 4, 26)).setTo(cv::Scalar(200, 200, 200));
  EXPECT_FALSE(photo_brows(hair.photo, hair.classes, hair.lm)[0].has_value());
  Scene blank = scene(200);
  EXPECT_FALSE(photo_brows(blank.photo, blank.classes, blank.lm)[0].has_value());
}

TEST(PhotoBrows, AStrandFarFromTheLandmarkLineStaysOut) {
  Scene s = scene(200);
  const cv::Mat truth = draw_brow(s, 48, 112, 44, 8, 50);
  cv::line(s.photo, {44, 62}, {116, 62}, cv::Scalar(50, 50, 50), 2);  // an eyelid crease at the band's foot
  const auto brows = photo_brows(s.photo, s.classes, s.lm);
  ASSERT_TRUE(brows[0].has_value());
  const cv::Mat ink = found_ink(*brows[0], s.photo.size());
  EXPECT_EQ(cv::countNonZero(ink.row(62)), 0);
  EXPECT_GT(iou(ink, truth), 0.75);
}

TEST(PhotoBrows, RandomBrowsAreFoundInsideTheirBandOrNotAtAll) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> skin(120, 240), x0(42, 52), x1(104, 118), thick(6, 10), top(42, 48);
  int found_clear = 0, clear = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int sk = skin(rng);
    Scene s = scene(sk);
    const int contrast = std::uniform_int_distribution<int>(0, sk - 10)(rng);
    const cv::Mat truth = draw_brow(s, x0(rng), x1(rng), top(rng), thick(rng), sk - contrast);
    cv::Mat noise(s.photo.size(), CV_8UC3);
    cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(4));
    s.photo += noise;
    const auto brows = photo_brows(s.photo, s.classes, s.lm);
    if (contrast >= 50) ++clear;
    if (!brows[0]) {
      EXPECT_LT(contrast, 50) << "trial " << trial << ": a clear brow was missed";
      continue;
    }
    const cv::Mat ink = found_ink(*brows[0], s.photo.size());
    EXPECT_EQ(cv::countNonZero(ink & ~(s.classes == kFirstBrow)), 0) << trial;
    EXPECT_GE(contrast, 10) << "trial " << trial << ": a brow found in noise";
    if (contrast >= 50) {
      ++found_clear;
      EXPECT_GT(iou(ink, truth), 0.7) << trial;
    }
  }
  EXPECT_GT(clear, 30);
  EXPECT_EQ(found_clear, clear);
}

TEST(PhotoBrows, AFilledBrowIsPastedAsDrawn) {
  cv::Mat classes(100, 200, CV_8UC1, cv::Scalar(kSkin));
  classes(cv::Rect(20, 40, 60, 12)).setTo(kFirstBrow);
  const cv::Mat global(100, 200, CV_8UC1, cv::Scalar(255));
  LocalSketch brow{cv::Rect(20, 40, 60, 12), cv::Mat(12, 60, CV_8UC1, cv::Scalar(255)), true};
  brow.sketch(cv::Rect(5, 3, 50, 6)).setTo(0);
  const cv::Mat out = replace_brows(global, classes, {brow, std::nullopt});
  EXPECT_EQ(cv::countNonZero(out == 0), 300);
}

}  // namespace
}  // namespace aisketch
