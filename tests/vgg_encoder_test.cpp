// The VGG-19 encoder: width follows the weights (a full-width random file the test writes, and the
// distilled pretrained encoder from ../shared when present), feature sizes halve three times, and
// bad weight files are refused.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/random_vgg.hpp"
#include "tests/support/test_paths.hpp"
#include "vision/synthesis/vgg_encoder.hpp"

namespace aisketch {
namespace {

using testing::write_random_vgg;

cv::Mat test_image(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::GaussianBlur(img, img, {5, 5}, 1.5);
  return img;
}

TEST(VggEncoder, FullWidthWeightsGiveFullWidthFeatures) {
  const auto dir = testing::temp_dir("vgg");
  const VggEncoder enc = VggEncoder::load(write_random_vgg(dir / "full.safetensors", {64, 128, 256, 512}));
  EXPECT_EQ(enc.widths(), (std::array<int, 4>{64, 128, 256, 512}));
  const auto m = enc.moments(test_image(48, 40));
  EXPECT_EQ(m[0].mean.size(), 64u);
  EXPECT_EQ(m[3].stddev.size(), 512u);
  for (const auto& level : m)
    for (float s : level.stddev) EXPECT_GT(s, 0.0f);
  const cv::Mat r41 = enc.relu4_1(test_image(48, 40));
  EXPECT_EQ(r41.rows, 512);
  EXPECT_EQ(r41.cols, 6 * 5);
  std::filesystem::remove_all(dir);
}

TEST(VggEncoder, BadWeightsAreRefused) {
  const auto dir = testing::temp_dir("vggbad");
  EXPECT_THROW(VggEncoder::load((dir / "missing.safetensors").string()), std::runtime_error);
  EXPECT_THROW(VggEncoder::load(write_random_vgg(dir / "broken.safetensors", {8, 8, 8, 8}, true)), std::runtime_error);
  const VggEncoder enc = VggEncoder::load(write_random_vgg(dir / "small.safetensors", {4, 4, 4, 4}));
  EXPECT_THROW(enc.moments(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(enc.moments(cv::Mat(8, 8, CV_8UC3)), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST(VggEncoder, DistilledPretrainedEncoderFromShared) {
  AISKETCH_REQUIRE_SHARED(shared);
  const VggEncoder enc = VggEncoder::load(shared + "/models/cd-vgg19-16x/encoder4_distilled.safetensors");
  EXPECT_EQ(enc.widths(), (std::array<int, 4>{16, 32, 64, 128}));
  // A flat image and a textured one differ in their style statistics.
  const auto flat = enc.moments(cv::Mat(64, 64, CV_8UC3, cv::Scalar(128, 128, 128)));
  const auto busy = enc.moments(test_image(64, 64));
  double diff = 0;
  for (std::size_t c = 0; c < flat[1].stddev.size(); ++c) diff += std::abs(flat[1].stddev[c] - busy[1].stddev[c]);
  EXPECT_GT(diff, 1e-2);
}

}  // namespace
}  // namespace aisketch
