#include "planning/raster_input.hpp"

#include <cstdint>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "planning/input_error.hpp"

namespace aisketch {

namespace {

uint32_t be32(const std::string& b, std::size_t i) {
  return (uint32_t(uint8_t(b[i])) << 24) | (uint32_t(uint8_t(b[i + 1])) << 16) | (uint32_t(uint8_t(b[i + 2])) << 8) | uint8_t(b[i + 3]);
}
uint32_t be16(const std::string& b, std::size_t i) { return (uint32_t(uint8_t(b[i])) << 8) | uint8_t(b[i + 1]); }
uint32_t le16(const std::string& b, std::size_t i) { return uint32_t(uint8_t(b[i])) | (uint32_t(uint8_t(b[i + 1])) << 8); }
uint32_t le32(const std::string& b, std::size_t i) { return le16(b, i) | (le16(b, i + 2) << 16); }

ImageHeader sniff_png(const std::string& b) {
  if (b.size() < 33 || b.compare(12, 4, "IHDR") != 0) throw InputError("truncated PNG header");
  if (b.find("IEND", b.size() >= 16 ? b.size() - 16 : 0) == std::string::npos) throw InputError("truncated PNG (no IEND chunk)");
  return {"png", int(be32(b, 16)), int(be32(b, 20))};
}

ImageHeader sniff_jpeg(const std::string& b) {
  std::size_t i = 2;
  ImageHeader h{"jpeg", 0, 0};
  while (i + 9 < b.size()) {
    if (uint8_t(b[i]) != 0xFF) { ++i; continue; }
    const uint8_t marker = uint8_t(b[i + 1]);
    if (marker == 0xFF) { ++i; continue; }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) { i += 2; continue; }
    const uint32_t len = be16(b, i + 2);
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      h.height = int(be16(b, i + 5));
      h.width = int(be16(b, i + 7));
      break;
    }
    i += 2 + len;
  }
  if (h.width == 0 || h.height == 0) throw InputError("JPEG without a frame header");
  const std::size_t tail = b.size() > 4096 ? b.size() - 4096 : 0;
  if (b.find("\xFF\xD9", tail) == std::string::npos) throw InputError("truncated JPEG (no end-of-image marker)");
  return h;
}

ImageHeader sniff_bmp(const std::string& b) {
  if (b.size() < 26) throw InputError("truncated BMP header");
  const uint32_t declared = le32(b, 2);
  if (declared > b.size()) throw InputError("truncated BMP (file shorter than its header says)");
  const int32_t w = int32_t(le32(b, 18)), hgt = int32_t(le32(b, 22));
  return {"bmp", w < 0 ? -w : w, hgt < 0 ? -hgt : hgt};
}

ImageHeader sniff_tiff(const std::string& b) {
  const bool le = b[0] == 'I';
  auto u16 = [&](std::size_t i) { return le ? le16(b, i) : be16(b, i); };
  auto u32 = [&](std::size_t i) { return le ? le32(b, i) : be32(b, i); };
  const std::size_t ifd = u32(4);
  if (ifd + 2 > b.size()) throw InputError("truncated TIFF header");
  const std::size_t n = u16(ifd);
  ImageHeader h{"tiff", 0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t e = ifd + 2 + 12 * k;
    if (e + 12 > b.size()) throw InputError("truncated TIFF directory");
    const uint32_t tag = u16(e), type = u16(e + 2);
    const uint32_t value = type == 3 ? u16(e + 8) : u32(e + 8);
    if (tag == 256) h.width = int(value);
    if (tag == 257) h.height = int(value);
  }
  if (h.width == 0 || h.height == 0) throw InputError("TIFF without image dimensions");
  return h;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError("cannot read '" + path + "'");
  return ss.str();
}

}  // namespace

ImageHeader sniff_image_header(const std::string& b) {
  if (b.empty()) throw InputError("the file is empty");
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return sniff_png(b);
  if (b.size() >= 3 && uint8_t(b[0]) == 0xFF && uint8_t(b[1]) == 0xD8 && uint8_t(b[2]) == 0xFF) return sniff_jpeg(b);
  if (b.size() >= 2 && b.compare(0, 2, "BM") == 0) return sniff_bmp(b);
  if (b.size() >= 8 && (b.compare(0, 4, "II*\0", 4) == 0 || b.compare(0, 4, "MM\0*", 4) == 0)) return sniff_tiff(b);
  throw InputError("not a PNG, JPEG, BMP or TIFF image");
}

cv::Mat read_gray_image(const std::string& path, const RasterInputOptions& options) {
  const std::string bytes = read_file(path);
  ImageHeader header;
  try {
    header = sniff_image_header(bytes);
  } catch (const InputError& e) {
    throw InputError("'" + path + "': " + e.what());
  }
  const double mp = double(header.width) * double(header.height) / 1e6;
  if (header.width <= 0 || header.height <= 0) throw InputError("'" + path + "': image has no pixels");
  if (mp > options.max_megapixels) {
    std::ostringstream os;
    os.precision(3);
    os << "'" << path << "': image is " << header.width << "x" << header.height << " (" << mp
       << " megapixels); the limit is " << options.max_megapixels;
    throw InputError(os.str());
  }
  cv::Mat raw = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw InputError("'" + path + "': the " + header.format + " data cannot be decoded (corrupt or truncated)");

  cv::Mat img;
  if (raw.depth() == CV_8U) img = raw;
  else if (raw.depth() == CV_16U) raw.convertTo(img, CV_8U, 1.0 / 257.0);
  else if (raw.depth() == CV_32F || raw.depth() == CV_64F) raw.convertTo(img, CV_8U, 255.0);
  else raw.convertTo(img, CV_8U);

  cv::Mat gray;
  switch (img.channels()) {
    case 1: gray = img; break;
    case 3: cv::cvtColor(img, gray, cv::COLOR_BGR2GRAY); break;
    case 4: {
      cv::Mat bgr, alpha, g;
      cv::cvtColor(img, bgr, cv::COLOR_BGRA2BGR);
      cv::extractChannel(img, alpha, 3);
      cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
      cv::Mat gf, af;
      g.convertTo(gf, CV_32F);
      alpha.convertTo(af, CV_32F, 1.0 / 255.0);
      cv::Mat composite = gf.mul(af) + (1.0f - af) * 255.0f;  // transparent means blank paper
      composite.convertTo(gray, CV_8U);
      break;
    }
    default: throw InputError("'" + path + "': unsupported channel count " + std::to_string(img.channels()));
  }
  return gray;
}

cv::Mat binarize(const cv::Mat& gray, double threshold) {
  cv::Mat ink;
  cv::compare(gray, cv::Scalar(threshold * 255.0), ink, cv::CMP_LT);
  return ink;
}

SketchRaster fit_to_paper(const cv::Mat& ink, double paper_width_mm, double paper_height_mm) {
  SketchRaster r;
  r.ink = ink;
  r.mm_per_px = std::min(paper_width_mm / ink.cols, paper_height_mm / ink.rows);
  r.origin_mm = Vec2((paper_width_mm - ink.cols * r.mm_per_px) / 2.0, (paper_height_mm - ink.rows * r.mm_per_px) / 2.0);
  return r;
}

}  // namespace aisketch
