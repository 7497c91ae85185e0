#include "io/jpeg_codec.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <jpeglib.h>

namespace aisketch {

namespace {

struct ErrorJump {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
};

void jump_out(j_common_ptr cinfo) { std::longjmp(reinterpret_cast<ErrorJump*>(cinfo->err)->jump, 1); }
void no_message(j_common_ptr) {}

// libjpeg's error manager that jumps back instead of exiting and prints nothing.
jpeg_error_mgr* quiet_jumping(ErrorJump& err) {
  jpeg_std_error(&err.mgr);
  err.mgr.error_exit = jump_out;
  err.mgr.output_message = no_message;
  return &err.mgr;
}

// Locals that outlive a longjmp live in the caller (`out`); nothing here has a destructor.
bool decode_into(const std::string& bytes, cv::Mat& out, bool& other_colours) {
  jpeg_decompress_struct cinfo;
  ErrorJump err;
  cinfo.err = quiet_jumping(err);
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK ||
      (cinfo.num_components != 1 && cinfo.num_components != 3)) {
    other_colours = true;
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  const bool gray = cinfo.num_components == 1;
  cinfo.out_color_space = gray ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&cinfo);
  out.create(int(cinfo.output_height), int(cinfo.output_width), gray ? CV_8UC1 : CV_8UC3);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out.ptr(int(cinfo.output_scanline));
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

bool encode_into(const cv::Mat& image, int quality, unsigned char** buffer, unsigned long* size) {
  jpeg_compress_struct cinfo;
  ErrorJump err;
  cinfo.err = quiet_jumping(err);
  if (setjmp(err.jump)) {
    jpeg_destroy_compress(&cinfo);
    return false;
  }
  jpeg_create_compress(&cinfo);
  jpeg_mem_dest(&cinfo, buffer, size);
  cinfo.image_width = JDIMENSION(image.cols);
  cinfo.image_height = JDIMENSION(image.rows);
  cinfo.input_components = image.channels();
  cinfo.in_color_space = image.channels() == 1 ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(image.ptr(int(cinfo.next_scanline)));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  return true;
}

}  // namespace

cv::Mat decode_jpeg(const std::string& bytes, bool* other_colours) {
  cv::Mat out;
  bool other = false;
  const bool ok = decode_into(bytes, out, other);
  if (other_colours) *other_colours = other;
  if (!ok) return {};
  return out;
}

std::string encode_jpeg(const cv::Mat& image, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw std::invalid_argument("a JPEG holds 8-bit images of 1 or 3 channels");
  }
  if (quality < 1 || quality > 100) throw std::invalid_argument("JPEG quality must be 1…100");
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  const bool ok = encode_into(image, quality, &buffer, &size);
  std::string out = ok ? std::string(reinterpret_cast<const char*>(buffer), size) : std::string();
  std::free(buffer);
  if (!ok) throw std::runtime_error("cannot encode a JPEG image");
  return out;
}

}  // namespace aisketch
