// The one ink convention (core/ink_mask.hpp): the binarizer's threshold, the picture of a mask, and
// the speck remover on hand-made specks and on random masks against its invariants.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"

namespace aisketch {
namespace {

TEST(InkMask, InkIsWhatIsDarkerThanTheThreshold) {
  cv::Mat gray(1, 256, CV_8UC1);
  for (int v = 0; v < 256; ++v) gray.at<uchar>(0, v) = uchar(v);
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const cv::Mat ink = ink_mask(gray, t);
    ASSERT_EQ(ink.type(), CV_8UC1);
    for (int v = 0; v < 256; ++v)
      EXPECT_EQ(ink.at<uchar>(0, v), v < t * 255.0 ? 255 : 0) << "gray " << v << " threshold " << t;
  }
  // The paper's 0.5: 127 is ink, 128 is paper; a float picture in 0…255 the same.
  cv::Mat f;
  gray.convertTo(f, CV_32F);
  EXPECT_EQ(cv::countNonZero(ink_mask(f, 0.5) != ink_mask(gray, 0.5)), 0);
  EXPECT_EQ(ink_mask(gray, 0.5).at<uchar>(0, 127), 255);
  EXPECT_EQ(ink_mask(gray, 0.5).at<uchar>(0, 128), 0);
}

TEST(InkMask, APictureIsItsMaskInverted) {
  cv::Mat gray(40, 50, CV_8UC1);
  cv::randu(gray, 0, 256);
  const cv::Mat ink = ink_mask(gray, 0.5);
  const cv::Mat picture = sketch_picture(ink);
  EXPECT_EQ(cv::countNonZero((picture == 0) != (ink == 255)), 0);
  EXPECT_EQ(cv::countNonZero((picture != 0) & (picture != 255)), 0);
  EXPECT_EQ(cv::countNonZero(ink_mask(picture, 0.5) != ink), 0) << "the picture binarizes back to the mask";
}

TEST(InkMask, SpecksUnderTheAreaGoAndEverythingElseStays) {
  cv::Mat ink = cv::Mat::zeros(120, 200, CV_8UC1);
  cv::line(ink, {10, 10}, {190, 10}, 255, 1);  // a thin line: 181 px
  // Specks of 1, 10, 39 and 40 px; the last is kept. Diagonal neighbours belong to one component.
  ink.at<uchar>(50, 20) = 255;
  ink(cv::Rect(40, 50, 5, 2)).setTo(255);
  ink(cv::Rect(60, 50, 13, 3)).setTo(255);
  ink(cv::Rect(100, 50, 8, 5)).setTo(255);
  for (int k = 0; k < 6; ++k) ink.at<uchar>(90 + k, 20 + k) = 255;  // a 6-px diagonal: one speck
  cv::Mat before = ink.clone();
  EXPECT_EQ(remove_ink_specks(ink, 40), 4);
  EXPECT_EQ(cv::countNonZero(ink), 181 + 40);
  EXPECT_EQ(cv::countNonZero(ink & ~before), 0);  // nothing is inked
  EXPECT_EQ(remove_ink_specks(ink, 40), 0);
  EXPECT_EQ(remove_ink_specks(before, 0), 0);
  EXPECT_EQ(remove_ink_specks(before, 1), 0);
  cv::Mat empty;
  EXPECT_EQ(remove_ink_specks(empty, 40), 0);
}

// Random masks: what stays is a subset, every component that stays is at least the area, every one
// that went was smaller, and the count is the number of components that went.
TEST(InkMask, RandomMasksKeepExactlyTheComponentsAtLeastTheArea) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 60; ++trial) {
    cv::Mat ink = cv::Mat::zeros(std::uniform_int_distribution<int>(1, 80)(rng),
                                 std::uniform_int_distribution<int>(1, 80)(rng), CV_8UC1);
    const int blobs = std::uniform_int_distribution<int>(0, 40)(rng);
    for (int b = 0; b < blobs; ++b) {
      const cv::Point c(std::uniform_int_distribution<int>(0, ink.cols - 1)(rng),
                        std::uniform_int_distribution<int>(0, ink.rows - 1)(rng));
      cv::circle(ink, c, std::uniform_int_distribution<int>(0, 5)(rng), 255, cv::FILLED);
    }
    const int min_area = std::uniform_int_distribution<int>(0, 60)(rng);
    const cv::Mat before = ink.clone();
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(before, labels, stats, centroids, 8, CV_32S);
    int small = 0;
    for (int i = 1; i < n; ++i) small += stats.at<int>(i, cv::CC_STAT_AREA) < min_area ? 1 : 0;
    const int removed = remove_ink_specks(ink, min_area);
    EXPECT_EQ(removed, min_area > 1 ? small : 0) << "trial " << trial;
    EXPECT_EQ(cv::countNonZero(ink & ~before), 0) << "trial " << trial;
    for (int y = 0; y < ink.rows; ++y)
      for (int x = 0; x < ink.cols; ++x) {
        const int l = labels.at<int>(y, x);
        if (l == 0) continue;
        const bool kept = stats.at<int>(l, cv::CC_STAT_AREA) >= min_area || min_area <= 1;
        ASSERT_EQ(ink.at<uchar>(y, x), kept ? 255 : 0) << "trial " << trial << " at " << x << "," << y;
      }
  }
}

TEST(InkMask, BinaryPictureIsTheMaskAsAPicture) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 40; ++trial) {
    cv::Mat gray(std::uniform_int_distribution<int>(1, 40)(rng), std::uniform_int_distribution<int>(1, 40)(rng),
                 CV_8UC1);
    cv::randu(gray, 0, 256);
    const double t = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const cv::Mat picture = binary_picture(gray, t), mask = ink_mask(gray, t);
    ASSERT_EQ(picture.type(), CV_8UC1);
    for (int y = 0; y < gray.rows; ++y)
      for (int x = 0; x < gray.cols; ++x) {
        ASSERT_EQ(picture.at<uchar>(y, x), gray.at<uchar>(y, x) < t * 255 ? 0 : 255) << "trial " << trial;
        ASSERT_EQ(picture.at<uchar>(y, x), mask.at<uchar>(y, x) ? 0 : 255) << "trial " << trial;
      }
  }
}

}  // namespace
}  // namespace aisketch
