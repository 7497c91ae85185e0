// Raster reading: every format and channel layout, and every kind of bad file refused with a reason.
#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "planning/raster_input.hpp"
#include "io/image_file.hpp"
#include "tests/support/image_bytes.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

using testing::encode;

class RasterInput : public ::testing::Test {
 protected:
  testing::ScratchDir dir{"raster"};
  std::string write(const std::string& name, const std::string& bytes) { return dir.write(name, bytes); }
  std::string error_of(const std::string& path, RasterInputOptions o = {}) {
    try {
      read_gray_image(path, o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(RasterInput, HeadersGiveTheSizeForEveryFormat) {
  const cv::Mat img(37, 53, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const std::string ext : {".png", ".jpg", ".bmp", ".tiff"}) {
    const ImageHeader h = sniff_image_header(encode(img, ext));
    EXPECT_EQ(h.width, 53) << ext;
    EXPECT_EQ(h.height, 37) << ext;
  }
}

TEST_F(RasterInput, GrayRgbAlphaAndSixteenBitAllReadAsGray) {
  cv::Mat gray(20, 30, CV_8UC1, cv::Scalar(255));
  gray(cv::Rect(5, 5, 10, 10)).setTo(0);
  cv::Mat rgb, rgba, deep;
  cv::cvtColor(gray, rgb, cv::COLOR_GRAY2BGR);
  cv::cvtColor(gray, rgba, cv::COLOR_GRAY2BGRA);
  rgba.at<cv::Vec4b>(0, 0) = cv::Vec4b(0, 0, 0, 0);  // transparent black is blank paper
  gray.convertTo(deep, CV_16U, 257.0);
  for (const auto& [name, img] : std::vector<std::pair<std::string, cv::Mat>>{
           {"g.png", gray}, {"c.png", rgb}, {"a.png", rgba}, {"d.png", deep}}) {
    const cv::Mat out = read_gray_image(write(name, encode(img, ".png")));
    ASSERT_EQ(out.type(), CV_8UC1) << name;
    EXPECT_EQ(out.at<uchar>(0, 0), 255) << name;
    EXPECT_EQ(out.at<uchar>(7, 7), 0) << name;
    EXPECT_EQ(cv::countNonZero(ink_mask(out, 0.5)), 100) << name;
  }
}

TEST_F(RasterInput, BadFilesAreRefusedWithAReason) {
  const std::string png = encode(cv::Mat(40, 40, CV_8UC1, cv::Scalar(128)), ".png");
  const std::string jpg = encode(cv::Mat(40, 40, CV_8UC3, cv::Scalar(1, 2, 3)), ".jpg");
  const std::string bmp = encode(cv::Mat(40, 40, CV_8UC3, cv::Scalar(1, 2, 3)), ".bmp");
  EXPECT_NE(error_of((dir / "missing.png").string()).find("cannot read"), std::string::npos);
  EXPECT_NE(error_of(write("empty.png", "")).find("empty"), std::string::npos);
  EXPECT_NE(error_of(write("text.png", "hello, I am not a picture\n")).find("not a PNG"), std::string::npos);
  EXPECT_NE(error_of(write("cut.png", png.substr(0, png.size() / 2))).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(write("cut.jpg", jpg.substr(0, jpg.size() / 2))).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(write("cut.bmp", bmp.substr(0, bmp.size() / 2))).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(write("head.png", png.substr(0, 20))).find("truncated"), std::string::npos);
  // Corrupt compressed data with an intact frame: the decoder refuses it.
  std::string broken = png;
  for (std::size_t i = 41; i < broken.size() - 16; ++i) broken[i] = char(0x5A);
  EXPECT_FALSE(error_of(write("broken.png", broken)).empty());
}

TEST_F(RasterInput, ImagesOverTheMegapixelLimitAreRefusedBeforeDecoding) {
  const std::string big = write("big.png", encode(cv::Mat(7100, 7100, CV_8UC1, cv::Scalar(255)), ".png"));
  const std::string err = error_of(big);
  EXPECT_NE(err.find("megapixels"), std::string::npos) << err;
  EXPECT_NE(err.find("7100x7100"), std::string::npos) << err;
  RasterInputOptions generous;
  generous.max_megapixels = 60;
  EXPECT_EQ(error_of(big, generous), "");
}

TEST_F(RasterInput, FitToPaperKeepsAspectAndCentres) {
  const SketchRaster r = fit_to_paper(cv::Mat(200, 100, CV_8UC1, cv::Scalar(0)), 160, 160);
  EXPECT_DOUBLE_EQ(r.mm_per_px, 0.8);
  EXPECT_DOUBLE_EQ(r.origin_mm.x(), 40.0);
  EXPECT_DOUBLE_EQ(r.origin_mm.y(), 0.0);
  const Vec2 far = r.px_to_mm({100, 200});
  EXPECT_DOUBLE_EQ(far.x(), 120.0);
  EXPECT_DOUBLE_EQ(far.y(), 160.0);
  EXPECT_LT((r.mm_to_px(r.px_to_mm({3.5, 7.25})) - Vec2(3.5, 7.25)).norm(), 1e-12);
}

}  // namespace
}  // namespace aisketch
