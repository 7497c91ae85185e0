// thin_ink against cv::ximgproc::thinning(THINNING_GUOHALL), which it replaces: the same pixels on
// random blobs, strokes and noise of every size, and the invariants of a thinning (a subset of the
// ink, a fixed point, every component kept).
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/ink_thinning.hpp"

namespace aisketch {
namespace {

cv::Mat random_mask(std::mt19937& rng) {
  cv::Mat m = cv::Mat::zeros(std::uniform_int_distribution<int>(1, 90)(rng),
                             std::uniform_int_distribution<int>(1, 90)(rng), CV_8UC1);
  auto pt = [&] {
    return cv::Point(std::uniform_int_distribution<int>(-5, m.cols + 5)(rng),
                     std::uniform_int_distribution<int>(-5, m.rows + 5)(rng));
  };
  const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
  for (int k = std::uniform_int_distribution<int>(0, 12)(rng); k > 0; --k) {
    if (kind == 0 || kind == 3) cv::line(m, pt(), pt(), 255, std::uniform_int_distribution<int>(1, 9)(rng));
    if (kind == 1 || kind == 3) cv::circle(m, pt(), std::uniform_int_distribution<int>(0, 12)(rng), 255, cv::FILLED);
    if (kind == 1) cv::circle(m, pt(), std::uniform_int_distribution<int>(0, 6)(rng), 0, cv::FILLED);  // holes
  }
  if (kind == 2) {
    cv::randu(m, 0, 256);
    m = m > 100;
  }
  return m;
}

TEST(InkThinning, MatchesOpenCvsGuoHallOnRandomMasks) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 400; ++trial) {
    const cv::Mat mask = random_mask(rng);
    cv::Mat theirs;
    cv::ximgproc::thinning(mask, theirs, cv::ximgproc::THINNING_GUOHALL);
    const cv::Mat ours = thin_ink(mask);
    ASSERT_EQ(ours.type(), CV_8UC1);
    ASSERT_EQ(cv::countNonZero(ours != theirs), 0) << "trial " << trial << ", " << mask.cols << "x" << mask.rows;
  }
}

TEST(InkThinning, GrayInputIsInkFromOneHundredTwentyEightUpAsInOpenCv) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 50; ++trial) {
    cv::Mat gray(std::uniform_int_distribution<int>(3, 40)(rng), std::uniform_int_distribution<int>(3, 40)(rng),
                 CV_8UC1);
    cv::randu(gray, 0, 256);
    cv::GaussianBlur(gray, gray, {5, 5}, 2);
    cv::Mat theirs;
    cv::ximgproc::thinning(gray, theirs, cv::ximgproc::THINNING_GUOHALL);
    EXPECT_EQ(cv::countNonZero(thin_ink(gray) != theirs), 0) << "trial " << trial;
  }
}

TEST(InkThinning, CentreLinesAreInkKeepEveryComponentAndAreAFixedPoint) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 200; ++trial) {
    cv::Mat mask = random_mask(rng), padded;
    cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    const cv::Mat thin = thin_ink(padded);
    EXPECT_EQ(cv::countNonZero(thin & ~padded), 0) << "trial " << trial << ": centre lines outside the ink";
    cv::Mat labels;
    const int before = cv::connectedComponents(padded, labels, 8), after = cv::connectedComponents(thin, labels, 8);
    EXPECT_EQ(after, before) << "trial " << trial << ": a component vanished or split";
    // A fixed point: thinning the centre lines again removes nothing.
    EXPECT_EQ(cv::countNonZero(thin_ink(thin) != thin), 0) << "trial " << trial;
  }
  EXPECT_EQ(cv::countNonZero(thin_ink(cv::Mat::zeros(5, 5, CV_8UC1))), 0);
}

}  // namespace
}  // namespace aisketch
