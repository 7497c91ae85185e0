// io/png_codec and io/jpeg_codec against OpenCV's imgcodecs, which they replace in the binary: every
// PNG colour type and bit depth (palettes, tRNS, gray+alpha and 1/2/4-bit gray written here with
// libpng, since OpenCV writes none of them), interlaced files, JPEGs of every quality, and the
// formats handed on to OpenCV (BMP, TIFF, WebP) decode to the same pixels as cv::imdecode.
#include <gtest/gtest.h>

#include <png.h>

#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/image_file.hpp"
#include "io/jpeg_codec.hpp"
#include "io/opencv_decoder.hpp"
#include "io/png_codec.hpp"

namespace aisketch {
namespace {

std::string bytes_of(const std::vector<uchar>& v) { return std::string(v.begin(), v.end()); }

cv::Mat opencv_decode(const std::string& bytes) {
  return cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
}

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size()) return false;
  return a.empty() || cv::norm(a, b, cv::NORM_INF) == 0;
}

cv::Mat random_image(std::mt19937& rng, int depth, int channels) {
  cv::Mat m(std::uniform_int_distribution<int>(1, 70)(rng), std::uniform_int_distribution<int>(1, 70)(rng),
            CV_MAKETYPE(depth, channels));
  cv::randu(m, 0, depth == CV_16U ? 65536 : 256);
  return m;
}

struct RawPng {
  int width = 0, height = 0, color_type = PNG_COLOR_TYPE_GRAY, bit_depth = 8;
  bool interlaced = false;
  std::vector<png_color> palette;
  std::vector<png_byte> trns_alpha;  // palette entries' alpha
  png_color_16 trns_colour{};        // gray or RGB key
  bool trns = false;
  std::vector<std::vector<png_byte>> rows;  // packed as the PNG stores them
};

void append(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void no_flush(png_structp) {}

std::string write_raw_png(RawPng& r) {
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ADD_FAILURE() << "libpng refused the test image";
    return {};
  }
  png_set_write_fn(png, &out, append, no_flush);
  png_set_IHDR(png, info, png_uint_32(r.width), png_uint_32(r.height), r.bit_depth, r.color_type,
               r.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  if (!r.palette.empty()) png_set_PLTE(png, info, r.palette.data(), int(r.palette.size()));
  if (r.trns)
    png_set_tRNS(png, info, r.trns_alpha.empty() ? nullptr : r.trns_alpha.data(), int(r.trns_alpha.size()),
                 &r.trns_colour);
  png_write_info(png, info);
  std::vector<png_bytep> rows;
  for (auto& row : r.rows) rows.push_back(row.data());
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

// A random PNG of one colour type and depth, with or without tRNS and interlacing.
std::string random_raw_png(std::mt19937& rng, int color_type, int bit_depth, bool trns, bool interlaced) {
  RawPng r;
  r.width = std::uniform_int_distribution<int>(1, 40)(rng);
  r.height = std::uniform_int_distribution<int>(1, 40)(rng);
  r.color_type = color_type, r.bit_depth = bit_depth, r.interlaced = interlaced, r.trns = trns;
  const int samples = color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_PALETTE ? 1
                      : color_type == PNG_COLOR_TYPE_GRAY_ALPHA                                 ? 2
                      : color_type == PNG_COLOR_TYPE_RGB                                        ? 3
                                                                                                : 4;
  const int max_value = (1 << bit_depth) - 1;
  if (color_type == PNG_COLOR_TYPE_PALETTE) {
    const int entries = std::uniform_int_distribution<int>(1, max_value + 1)(rng);
    for (int i = 0; i < entries; ++i) r.palette.push_back({png_byte(rng()), png_byte(rng()), png_byte(rng())});
    if (trns) {
      const int alphas = std::uniform_int_distribution<int>(1, entries)(rng);
      for (int i = 0; i < alphas; ++i) r.trns_alpha.push_back(png_byte(rng()));
    }
  }
  if (trns && color_type != PNG_COLOR_TYPE_PALETTE) {
    r.trns_colour.gray = png_uint_16(rng() & unsigned(max_value));
    r.trns_colour.red = png_uint_16(rng() & unsigned(max_value)),
    r.trns_colour.green = png_uint_16(rng() & unsigned(max_value)),
    r.trns_colour.blue = png_uint_16(rng() & unsigned(max_value));
  }
  const int value_limit = color_type == PNG_COLOR_TYPE_PALETTE ? int(r.palette.size()) - 1 : max_value;
  const std::size_t row_bytes = (std::size_t(r.width) * std::size_t(samples) * std::size_t(bit_depth) + 7) / 8;
  for (int y = 0; y < r.height; ++y) {
    std::vector<png_byte> row(row_bytes, 0);
    for (int s = 0; s < r.width * samples; ++s) {
      const unsigned v = unsigned(std::uniform_int_distribution<int>(0, value_limit)(rng));
      if (bit_depth == 16) {
        row[std::size_t(2 * s)] = png_byte(v >> 8), row[std::size_t(2 * s + 1)] = png_byte(v);
      } else {
        const std::size_t bit = std::size_t(s) * std::size_t(bit_depth);
        row[bit / 8] = png_byte(row[bit / 8] | (v << (8 - bit_depth - bit % 8)));
      }
    }
    r.rows.push_back(std::move(row));
  }
  return write_raw_png(r);
}

TEST(PngCodec, EveryColourTypeAndDepthDecodesAsOpenCvDoes) {
  std::mt19937 rng(11);
  const std::vector<std::pair<int, std::vector<int>>> kinds = {{PNG_COLOR_TYPE_GRAY, {1, 2, 4, 8, 16}},
                                                               {PNG_COLOR_TYPE_PALETTE, {1, 2, 4, 8}},
                                                               {PNG_COLOR_TYPE_GRAY_ALPHA, {8, 16}},
                                                               {PNG_COLOR_TYPE_RGB, {8, 16}},
                                                               {PNG_COLOR_TYPE_RGB_ALPHA, {8, 16}}};
  int checked = 0;
  for (const auto& [type, depths] : kinds)
    for (const int depth : depths)
      for (int trns = 0; trns < 2; ++trns) {
        if (trns && (type & PNG_COLOR_MASK_ALPHA)) continue;  // tRNS is not allowed beside an alpha channel
        for (int interlaced = 0; interlaced < 2; ++interlaced)
          for (int trial = 0; trial < 4; ++trial) {
            const std::string png = random_raw_png(rng, type, depth, trns, interlaced);
            const cv::Mat ours = decode_png(png), theirs = opencv_decode(png);
            ASSERT_FALSE(theirs.empty());
            EXPECT_TRUE(same_pixels(ours, theirs))
                << "colour type " << type << ", " << depth << " bit, tRNS " << trns << ", interlaced " << interlaced
                << ": ours " << ours.size() << " type " << ours.type() << ", OpenCV's type " << theirs.type();
            ++checked;
          }
      }
  EXPECT_EQ(checked, 4 * 2 * (5 * 2 + 4 * 2 + 2 + 2 * 2 + 2));
}

TEST(PngCodec, EncodedImagesRoundTripAndMatchOpenCvsBytes) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 60; ++trial) {
    const int depth = trial % 2 ? CV_16U : CV_8U, channels = std::vector<int>{1, 3, 4}[std::size_t(trial % 3)];
    const cv::Mat img = random_image(rng, depth, channels);
    const std::string ours = encode_png(img);
    EXPECT_TRUE(same_pixels(decode_png(ours), img)) << "trial " << trial;
    EXPECT_TRUE(same_pixels(opencv_decode(ours), img)) << "trial " << trial;
    std::vector<uchar> theirs;
    ASSERT_TRUE(cv::imencode(".png", img, theirs));
    EXPECT_EQ(ours, bytes_of(theirs)) << "trial " << trial << ": the same libpng settings as OpenCV's default";
  }
  EXPECT_THROW(encode_png(cv::Mat(4, 4, CV_32FC1)), std::invalid_argument);
  EXPECT_THROW(encode_png(cv::Mat(4, 4, CV_8UC2)), std::invalid_argument);
  EXPECT_THROW(encode_png(cv::Mat()), std::invalid_argument);
}

TEST(PngCodec, DamagedFilesGiveAnEmptyImage) {
  std::mt19937 rng(13);
  std::vector<uchar> good;
  cv::imencode(".png", random_image(rng, CV_8U, 3), good);
  const std::string png = bytes_of(good);
  EXPECT_TRUE(decode_png("").empty());
  EXPECT_TRUE(decode_png(png.substr(0, png.size() / 2)).empty());
  for (int trial = 0; trial < 200; ++trial) {
    std::string bad = png;
    for (int k = 0; k < 4; ++k) bad[std::size_t(rng() % bad.size())] = char(rng());
    const cv::Mat ours = decode_png(bad);  // must not crash; when both decode, they agree
    const cv::Mat theirs = opencv_decode(bad);
    if (!ours.empty() && !theirs.empty()) {
      EXPECT_TRUE(same_pixels(ours, theirs)) << "trial " << trial;
    }
  }
}

TEST(JpegCodec, GrayAndColourJpegsDecodeAsOpenCvDoes) {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 60; ++trial) {
    const int channels = trial % 2 ? 3 : 1;
    cv::Mat img = random_image(rng, CV_8U, channels);
    cv::GaussianBlur(img, img, {5, 5}, 1.5);
    std::vector<uchar> buf;
    const int quality = std::uniform_int_distribution<int>(5, 100)(rng);
    std::vector<int> params = {cv::IMWRITE_JPEG_QUALITY, quality};
    if (trial % 5 == 0) params.insert(params.end(), {cv::IMWRITE_JPEG_PROGRESSIVE, 1});
    ASSERT_TRUE(cv::imencode(".jpg", img, buf, params));
    const std::string jpeg = bytes_of(buf);
    bool other = true;
    EXPECT_TRUE(same_pixels(decode_jpeg(jpeg, &other), opencv_decode(jpeg)))
        << "trial " << trial << " quality " << quality;
    EXPECT_FALSE(other);
  }
}

TEST(JpegCodec, EncodedJpegsMatchOpenCvsBytesAtItsDefaultQuality) {
  std::mt19937 rng(15);
  for (int trial = 0; trial < 20; ++trial) {
    const cv::Mat img = random_image(rng, CV_8U, trial % 2 ? 3 : 1);
    std::vector<uchar> theirs;
    ASSERT_TRUE(cv::imencode(".jpg", img, theirs));
    EXPECT_EQ(encode_jpeg(img, 95), bytes_of(theirs)) << "trial " << trial;
  }
  EXPECT_THROW(encode_jpeg(cv::Mat(4, 4, CV_8UC4), 90), std::invalid_argument);
  EXPECT_THROW(encode_jpeg(cv::Mat(4, 4, CV_8UC3), 0), std::invalid_argument);
}

TEST(JpegCodec, DamagedFilesGiveAnEmptyImageOrOpenCvsPixels) {
  std::mt19937 rng(16);
  std::vector<uchar> good;
  cv::imencode(".jpg", random_image(rng, CV_8U, 3), good);
  const std::string jpeg = bytes_of(good);
  EXPECT_TRUE(decode_jpeg("").empty());
  EXPECT_TRUE(decode_jpeg("\xFF\xD8\xFF").empty());
  for (int trial = 0; trial < 200; ++trial) {
    std::string bad = jpeg;
    for (int k = 0; k < 3; ++k) bad[std::size_t(rng() % bad.size())] = char(rng());
    const cv::Mat ours = decode_jpeg(bad), theirs = opencv_decode(bad);
    if (!ours.empty() && !theirs.empty()) {
      EXPECT_TRUE(same_pixels(ours, theirs)) << "trial " << trial;
    }
  }
}

TEST(OpenCvDecoder, OtherFormatsDecodeThroughTheOpenedLibrary) {
  std::mt19937 rng(17);
  for (const char* ext : {".bmp", ".tiff", ".webp"}) {
    const cv::Mat img = random_image(rng, CV_8U, 3);
    std::vector<uchar> buf;
    std::vector<int> params;
    if (std::string(ext) == ".webp") params = {cv::IMWRITE_WEBP_QUALITY, 101};  // lossless
    ASSERT_TRUE(cv::imencode(ext, img, buf, params)) << ext;
    EXPECT_TRUE(same_pixels(decode_with_opencv(bytes_of(buf)), img)) << ext;
    EXPECT_TRUE(same_pixels(decode_image_bytes(bytes_of(buf), std::string("x") + ext, {100, true}), img)) << ext;
  }
  EXPECT_TRUE(decode_with_opencv("not an image").empty());
}

TEST(ImageFile, WrittenFilesReadBackByExtension) {
  const std::string dir = testing::TempDir();
  std::mt19937 rng(18);
  const cv::Mat gray = random_image(rng, CV_8U, 1), bgr = random_image(rng, CV_8U, 3);
  write_image_file(dir + "/w.png", bgr);
  EXPECT_TRUE(same_pixels(read_image_file(dir + "/w.png", {100, true}), bgr));
  write_image_file(dir + "/w.PNG", gray);
  EXPECT_TRUE(same_pixels(read_image_file(dir + "/w.PNG", {100, false}), gray));
  write_image_file(dir + "/w.jpg", bgr);
  EXPECT_EQ(read_image_file(dir + "/w.jpg", {100, true}).size(), bgr.size());
  EXPECT_THROW(write_image_file(dir + "/w.gif", bgr), std::runtime_error);
  EXPECT_THROW(write_image_file(dir + "/no/such/dir/w.png", bgr), std::runtime_error);
}

}  // namespace
}  // namespace aisketch
