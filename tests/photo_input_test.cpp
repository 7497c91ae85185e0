// Photo reading: every colour layout and orientation arrives upright as 8-bit BGR, and every bad
// picture of the vision issue is converted or refused with a reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <jpeglib.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "tests/support/image_bytes.hpp"
#include "tests/support/test_paths.hpp"
#include "io/image_file.hpp"
#include "vision/portrait_pipeline.hpp"

namespace aisketch {
namespace {

using testing::encode;

// A CMYK JPEG as Adobe writes them (inverted), with libjpeg since OpenCV cannot write one.
std::string cmyk_jpeg(const cv::Mat& bgr) {
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* mem = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &mem, &size);
  c.image_width = JDIMENSION(bgr.cols);
  c.image_height = JDIMENSION(bgr.rows);
  c.input_components = 4;
  c.in_color_space = JCS_CMYK;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 95, TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<unsigned char> row(std::size_t(bgr.cols) * 4);
  while (c.next_scanline < c.image_height) {
    const cv::Vec3b* px = bgr.ptr<cv::Vec3b>(int(c.next_scanline));
    for (int x = 0; x < bgr.cols; ++x) {
      const double r = px[x][2] / 255.0, g = px[x][1] / 255.0, b = px[x][0] / 255.0;
      const double k = 1 - std::max({r, g, b});
      const double cc = k < 1 ? (1 - r - k) / (1 - k) : 0, m = k < 1 ? (1 - g - k) / (1 - k) : 0,
                   y = k < 1 ? (1 - b - k) / (1 - k) : 0;
      // Adobe CMYK JPEGs store inverted values.
      row[std::size_t(4 * x)] = uchar(255 - std::lround(cc * 255));
      row[std::size_t(4 * x + 1)] = uchar(255 - std::lround(m * 255));
      row[std::size_t(4 * x + 2)] = uchar(255 - std::lround(y * 255));
      row[std::size_t(4 * x + 3)] = uchar(255 - std::lround(k * 255));
    }
    JSAMPROW rows[1] = {row.data()};
    jpeg_write_scanlines(&c, rows, 1);
  }
  jpeg_finish_compress(&c);
  std::string out(reinterpret_cast<char*>(mem), size);
  jpeg_destroy_compress(&c);
  std::free(mem);
  return out;
}

// Inserts an EXIF APP1 segment holding only an orientation tag right after the JPEG's SOI marker.
std::string with_exif_orientation(const std::string& jpeg, int orientation) {
  std::string tiff = std::string("MM\0*", 4) + std::string("\0\0\0\x08", 4);  // big-endian, IFD at 8
  tiff += std::string("\0\x01", 2);                                           // one entry
  tiff += std::string("\x01\x12\0\x03\0\0\0\x01", 8) + char(0) + char(orientation) + std::string("\0\0", 2);
  tiff += std::string("\0\0\0\0", 4);  // no next IFD
  const std::string payload = std::string("Exif\0\0", 6) + tiff;
  const std::size_t len = payload.size() + 2;
  const std::string app1 = std::string("\xFF\xE1", 2) + char(len >> 8) + char(len & 0xFF) + payload;
  return jpeg.substr(0, 2) + app1 + jpeg.substr(2);
}

// The smallest two-frame animated GIF.
std::string animated_gif() {
  std::string g = "GIF89a";
  g += std::string("\x02\0\x02\0\x80\0\0", 7) + std::string("\0\0\0\xff\xff\xff", 6);
  g += std::string("\x21\xFF\x0BNETSCAPE2.0\x03\x01\0\0\0", 19);
  for (int frame = 0; frame < 2; ++frame) {
    g += std::string("\x21\xF9\x04\0\x0A\0\0\0", 8);
    g += std::string("\x2C\0\0\0\0\x02\0\x02\0\0", 10) + std::string("\x02\x02\x44\x01\0", 5);
  }
  return g + ";";
}

class PhotoInput : public ::testing::Test {
 protected:
  testing::ScratchDir dir{"photo"};
  std::string write(const std::string& name, const std::string& bytes) { return dir.write(name, bytes); }
  std::string error_of(const std::string& path) {
    try {
      read_photo(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  // A picture whose top-left quadrant is red, so orientation and colour can be checked.
  static cv::Mat marked(int w, int h) {
    cv::Mat m(h, w, CV_8UC3, cv::Scalar(200, 200, 200));
    m(cv::Rect(0, 0, w / 2, h / 2)).setTo(cv::Scalar(0, 0, 220));
    return m;
  }
};

TEST_F(PhotoInput, GrayAlphaAndSixteenBitBecomeEightBitBgr) {
  cv::Mat gray(40, 60, CV_8UC1, cv::Scalar(90)), rgba(40, 60, CV_8UC4, cv::Scalar(10, 20, 200, 255)), deep;
  rgba(cv::Rect(0, 0, 10, 10)).setTo(cv::Scalar(0, 0, 0, 0));  // transparent is white paper
  marked(60, 40).convertTo(deep, CV_16UC3, 257.0);
  const cv::Mat g = read_photo(write("g.png", encode(gray, ".png")));
  ASSERT_EQ(g.type(), CV_8UC3);
  EXPECT_EQ(g.at<cv::Vec3b>(5, 5), cv::Vec3b(90, 90, 90));
  const cv::Mat a = read_photo(write("a.png", encode(rgba, ".png")));
  EXPECT_EQ(a.at<cv::Vec3b>(5, 5), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(a.at<cv::Vec3b>(30, 30), cv::Vec3b(10, 20, 200));
  const cv::Mat d = read_photo(write("d.png", encode(deep, ".png")));
  ASSERT_EQ(d.type(), CV_8UC3);
  EXPECT_EQ(d.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 220));
}

TEST_F(PhotoInput, CmykJpegIsConvertedToBgr) {
  const cv::Mat bgr = read_photo(write("cmyk.jpg", cmyk_jpeg(marked(64, 48))));
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), cv::Size(64, 48));
  const cv::Vec3b red = bgr.at<cv::Vec3b>(8, 8), grey = bgr.at<cv::Vec3b>(40, 56);
  EXPECT_GT(red[2], 180);
  EXPECT_LT(red[0], 60);
  EXPECT_NEAR(grey[0], 200, 12);
  EXPECT_NEAR(grey[2], 200, 12);
}

TEST_F(PhotoInput, ExifOrientationIsHonoured) {
  // Stored landscape with the red block top-left; orientation 6 means "rotate 90° clockwise to view".
  const std::string jpeg = encode(marked(80, 40), ".jpg");
  const ImageHeader h = sniff_image_header(with_exif_orientation(jpeg, 6));
  EXPECT_EQ(h.orientation, 6);
  const cv::Mat up = read_photo(write("rot.jpg", with_exif_orientation(jpeg, 6)));
  ASSERT_EQ(up.size(), cv::Size(40, 80));
  EXPECT_GT(up.at<cv::Vec3b>(10, 30)[2], 180);  // red now top-right
  EXPECT_LT(up.at<cv::Vec3b>(10, 5)[2], 215);
  for (int o = 1; o <= 8; ++o) {
    const cv::Mat m =
        read_photo(write(std::string("o").append(std::to_string(o)).append(".jpg"), with_exif_orientation(jpeg, o)));
    EXPECT_EQ(m.size(), o >= 5 ? cv::Size(40, 80) : cv::Size(80, 40)) << o;
    EXPECT_EQ(m.size(), apply_exif_orientation(marked(80, 40), o).size()) << o;
  }
}

TEST_F(PhotoInput, BadPicturesAreRefusedWithAReason) {
  const std::string jpg = encode(marked(64, 64), ".jpg");
  EXPECT_NE(
      error_of(write("one.png", encode(cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)), ".png"))).find("at least 16 px"),
      std::string::npos);
  EXPECT_NE(error_of(write("strip.png", encode(cv::Mat(200, 30000, CV_8UC3, cv::Scalar(50, 60, 70)), ".png")))
                .find("aspect ratio"),
            std::string::npos);
  EXPECT_NE(error_of(write("anim.gif", animated_gif())).find("GIF"), std::string::npos);
  EXPECT_NE(error_of(write("cut.jpg", jpg.substr(0, jpg.size() / 2))).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(write("text.jpg", "this is a text file, not a photo\n")).find("not a PNG, JPEG"),
            std::string::npos);
  EXPECT_NE(error_of(write("empty.jpg", "")).find("empty"), std::string::npos);
  EXPECT_NE(error_of((dir / "missing.jpg").string()).find("cannot read"), std::string::npos);
  // Found by fuzzing: a BMP width of INT32_MIN, whose magnitude overflowed an int.
  std::string bmp = "BM" + std::string(24, '\0');
  bmp[2] = 26;
  bmp[21] = char(0x80);
  EXPECT_NE(error_of(write("min.bmp", bmp)).find("implausible size"), std::string::npos);
}

}  // namespace
}  // namespace aisketch
