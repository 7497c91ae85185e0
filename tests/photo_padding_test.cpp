// Flat padding at a photo's edge (vision/photo_padding): black and white frames of random widths and
// rotated wedges around random photo-like content are found and filled, and dark or white backdrops
// around a person-shaped blob, or photos with no padding at all, are left alone.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "vision/photo_padding.hpp"

namespace aisketch {
namespace {

// Smooth mid-tone "photo" content: no pixel near pure black or white.
cv::Mat content(cv::Size size, std::mt19937& rng) {
  cv::Mat small(8, 6, CV_8UC3), out;
  cv::theRNG().state = rng();
  cv::randu(small, cv::Scalar::all(60), cv::Scalar::all(200));
  cv::resize(small, out, size, 0, 0, cv::INTER_CUBIC);
  cv::Mat noise(size, CV_8UC3);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(4));
  out += noise;
  return out;
}

TEST(PhotoPadding, FramesOfRandomWidthsAreFoundAndFilled) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const cv::Size size(300 + int(rng() % 200), 300 + int(rng() % 200));
    cv::Mat photo = content(size, rng);
    const int l = 4 + int(rng() % 30), t = 4 + int(rng() % 30), r = int(rng() % 30), b = int(rng() % 30);
    const bool white = trial % 3 == 2;
    const cv::Scalar pad = white ? cv::Scalar::all(250) : cv::Scalar::all(int(rng() % 8));
    photo(cv::Rect(0, 0, l, size.height)).setTo(pad);
    photo(cv::Rect(0, 0, size.width, t)).setTo(pad);
    photo(cv::Rect(size.width - r, 0, r, size.height)).setTo(pad);
    photo(cv::Rect(0, size.height - b, size.width, b)).setTo(pad);
    const cv::Mat mask = photo_padding(photo);
    const int frame = size.area() - (size.width - l - r) * (size.height - t - b);
    EXPECT_GE(cv::countNonZero(mask), frame) << trial;
    EXPECT_LE(cv::countNonZero(mask), frame + 2 * 2 * (size.width + size.height) + 16)
        << trial << ": only a 2 px ring beyond the frame";
    int filled = 0;
    const cv::Mat out = fill_photo_padding(photo, {}, &filled);
    EXPECT_EQ(filled, cv::countNonZero(mask));
    cv::Mat flat;
    cv::inRange(out, white ? cv::Scalar::all(231) : cv::Scalar::all(0),
                white ? cv::Scalar::all(255) : cv::Scalar::all(24), flat);
    EXPECT_EQ(cv::countNonZero(flat), 0) << trial << ": no padding colour is left";
    // Content pixels are untouched.
    for (int y = t + 2; y < size.height - b - 2; y += 7)
      for (int x = l + 2; x < size.width - r - 2; x += 7)
        EXPECT_EQ(out.at<cv::Vec3b>(y, x), photo.at<cv::Vec3b>(y, x)) << trial;
  }
}

TEST(PhotoPadding, ARotatedWedgeIsPadding) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    cv::Mat photo = content({400, 520}, rng);
    const int a = 300 + int(rng() % 60), b = 330 + int(rng() % 60);
    const std::vector<cv::Point> wedge = {{a, 0}, {400, 0}, {400, 520}, {b, 520}};
    cv::fillConvexPoly(photo, wedge, cv::Scalar::all(0));
    EXPECT_GT(cv::countNonZero(photo_padding(photo)), 0) << trial;
  }
}

TEST(PhotoPadding, BackdropsAroundAPersonAndPlainPhotosAreNotPadding) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const bool white = trial % 2;
    cv::Mat photo(520, 400, CV_8UC3, white ? cv::Scalar::all(252) : cv::Scalar::all(3));
    // Head and shoulders: an ellipse on a wide rounded body, touching the bottom edge.
    cv::Mat person = content(photo.size(), rng), mask = cv::Mat::zeros(photo.size(), CV_8UC1);
    cv::ellipse(mask, {200 + int(rng() % 40) - 20, 200}, {80 + int(rng() % 30), 110}, 0, 0, 360, 255, cv::FILLED);
    cv::ellipse(mask, {200, 520}, {180 + int(rng() % 20), 170}, 0, 0, 360, 255, cv::FILLED);
    person.copyTo(photo, mask);
    EXPECT_EQ(cv::countNonZero(photo_padding(photo)), 0) << trial;
    EXPECT_EQ(cv::countNonZero(photo_padding(content(photo.size(), rng))), 0) << trial;
    // A small figure low in the picture: most rows are backdrop from edge to edge.
    cv::Mat small(520, 400, CV_8UC3, white ? cv::Scalar::all(252) : cv::Scalar::all(3)),
        m2 = cv::Mat::zeros(small.size(), CV_8UC1);
    cv::ellipse(m2, {200, 470}, {60, 50}, 0, 0, 360, 255, cv::FILLED);
    cv::ellipse(m2, {200, 540}, {120, 60}, 0, 0, 360, 255, cv::FILLED);
    content(small.size(), rng).copyTo(small, m2);
    EXPECT_EQ(cv::countNonZero(photo_padding(small)), 0) << trial;
  }
}

}  // namespace
}  // namespace aisketch
