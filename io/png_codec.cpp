#include "io/png_codec.hpp"

#include <png.h>
#include <zlib.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace aisketch {

namespace {

struct Reader {
  const std::string* bytes;
  std::size_t at;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->at + n > r->bytes->size()) png_error(png, "truncated");
  std::memcpy(out, r->bytes->data() + r->at, n);
  r->at += n;
}

void write_to_string(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

void flush_nothing(png_structp) {}

void quiet_warning(png_structp, png_const_charp) {}

// Everything between setjmp and a png_error lives outside this frame (`out`, `rows`), so the longjmp
// skips no destructor.
bool decode_into(const std::string& bytes, cv::Mat& out, std::vector<png_bytep>& rows) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, quiet_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  Reader reader{&bytes, 0};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, read_from_memory);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  const bool colour = (color_type & PNG_COLOR_MASK_COLOR) != 0;  // palettes included
  // As OpenCV reads them: a tRNS chunk makes colour and palette images BGRA, and is dropped from gray ones.
  const bool trns = colour && png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  const bool alpha = (color_type & PNG_COLOR_MASK_ALPHA) != 0 || trns;
  const int channels = alpha ? 4 : colour ? 3 : 1;
  const int depth = bit_depth == 16 ? CV_16U : CV_8U;
  if (bit_depth == 16) png_set_swap(png);  // host order (little-endian) for CV_16U
  if (bit_depth < 8) png_set_packing(png);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (trns) png_set_tRNS_to_alpha(png);
  if (channels == 4 && !colour) png_set_gray_to_rgb(png);
  if (channels >= 3) png_set_bgr(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_channels(png, info) != channels ||
      png_get_rowbytes(png, info) != png_size_t(width) * png_size_t(channels) * (bit_depth == 16 ? 2 : 1)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  out.create(int(height), int(width), CV_MAKETYPE(depth, channels));
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = out.ptr(int(y));
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool encode_into(const cv::Mat& image, std::string& out, std::vector<png_bytep>& rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, quiet_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, write_to_string, flush_nothing);
  const int channels = image.channels();
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  const int bit_depth = image.depth() == CV_16U ? 16 : 8;
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, png_uint_32(image.cols), png_uint_32(image.rows), bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (channels >= 3) png_set_bgr(png);
  if (bit_depth == 16) png_set_swap(png);
  rows.resize(std::size_t(image.rows));
  for (int y = 0; y < image.rows; ++y) rows[std::size_t(y)] = const_cast<png_bytep>(image.ptr(y));
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

cv::Mat decode_png(const std::string& bytes) {
  cv::Mat out;
  std::vector<png_bytep> rows;
  if (!decode_into(bytes, out, rows)) return {};
  return out;
}

std::string encode_png(const cv::Mat& image) {
  const int c = image.channels();
  if (image.empty() || (image.depth() != CV_8U && image.depth() != CV_16U) || (c != 1 && c != 3 && c != 4)) {
    throw std::invalid_argument("a PNG holds 8- or 16-bit images of 1, 3 or 4 channels");
  }
  const cv::Mat continuous = image.isContinuous() ? image : image.clone();
  std::string out;
  std::vector<png_bytep> rows;
  if (!encode_into(continuous, out, rows)) throw std::runtime_error("cannot encode a PNG image");
  return out;
}

}  // namespace aisketch
