#include "io/image_file.hpp"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "io/jpeg_codec.hpp"
#include "io/opencv_decoder.hpp"
#include "io/png_codec.hpp"

namespace aisketch {

namespace {

uint32_t be32(const std::string& b, std::size_t i) {
  return (uint32_t(uint8_t(b[i])) << 24) | (uint32_t(uint8_t(b[i + 1])) << 16) | (uint32_t(uint8_t(b[i + 2])) << 8) |
         uint8_t(b[i + 3]);
}
uint32_t be16(const std::string& b, std::size_t i) { return (uint32_t(uint8_t(b[i])) << 8) | uint8_t(b[i + 1]); }
uint32_t le16(const std::string& b, std::size_t i) {
  return uint32_t(uint8_t(b[i])) | (uint32_t(uint8_t(b[i + 1])) << 8);
}
uint32_t le32(const std::string& b, std::size_t i) { return le16(b, i) | (le16(b, i + 2) << 16); }
uint32_t le24(const std::string& b, std::size_t i) { return le16(b, i) | (uint32_t(uint8_t(b[i + 2])) << 16); }

// Reads one TIFF directory (the EXIF block of a JPEG is a TIFF file); base is where the TIFF header starts.
struct TiffFields {
  int width = 0, height = 0, orientation = 1;
};
TiffFields read_tiff_ifd0(const std::string& b, std::size_t base, std::size_t end) {
  TiffFields f;
  if (base + 8 > end) return f;
  const bool le = b[base] == 'I';
  auto u16 = [&](std::size_t i) { return le ? le16(b, i) : be16(b, i); };
  auto u32 = [&](std::size_t i) { return le ? le32(b, i) : be32(b, i); };
  const std::size_t ifd = base + u32(base + 4);
  if (ifd + 2 > end) throw InputError("truncated TIFF header");
  const std::size_t n = u16(ifd);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t e = ifd + 2 + 12 * k;
    if (e + 12 > end) throw InputError("truncated TIFF directory");
    const uint32_t tag = u16(e), type = u16(e + 2);
    const uint32_t value = type == 3 ? u16(e + 8) : u32(e + 8);
    if (tag == 256) f.width = int(value);
    if (tag == 257) f.height = int(value);
    if (tag == 274 && value >= 1 && value <= 8) f.orientation = int(value);
  }
  return f;
}

ImageHeader sniff_png(const std::string& b) {
  if (b.size() < 33 || b.compare(12, 4, "IHDR") != 0) throw InputError("truncated PNG header");
  if (b.find("acTL") != std::string::npos && b.find("acTL") < b.find("IDAT"))
    throw InputError("animated PNG is not supported; save one frame as a still image");
  if (b.find("IEND", b.size() >= 16 ? b.size() - 16 : 0) == std::string::npos)
    throw InputError("truncated PNG (no IEND chunk)");
  return {"png", int(be32(b, 16)), int(be32(b, 20)), 1};
}

ImageHeader sniff_jpeg(const std::string& b) {
  std::size_t i = 2;
  ImageHeader h{"jpeg", 0, 0, 1};
  while (i + 9 < b.size()) {
    if (uint8_t(b[i]) != 0xFF) {
      ++i;
      continue;
    }
    const uint8_t marker = uint8_t(b[i + 1]);
    if (marker == 0xFF) {
      ++i;
      continue;
    }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
      i += 2;
      continue;
    }
    const uint32_t len = be16(b, i + 2);
    if (marker == 0xE1 && len >= 8 && i + 2 + len <= b.size() && b.compare(i + 4, 6, std::string("Exif\0\0", 6)) == 0) {
      h.orientation = read_tiff_ifd0(b, i + 10, i + 2 + len).orientation;
    }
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
  // Signed in the format (a negative height is a top-down bitmap); INT32_MIN has no magnitude.
  const int64_t w = int32_t(le32(b, 18)), hgt = int32_t(le32(b, 22));
  const int64_t aw = w < 0 ? -w : w, ah = hgt < 0 ? -hgt : hgt;
  if (aw > (1 << 20) || ah > (1 << 20)) throw InputError("BMP header gives an implausible size");
  return {"bmp", int(aw), int(ah), 1};
}

ImageHeader sniff_tiff(const std::string& b) {
  const TiffFields f = read_tiff_ifd0(b, 0, b.size());
  if (f.width == 0 || f.height == 0) throw InputError("TIFF without image dimensions");
  return {"tiff", f.width, f.height, f.orientation};
}

ImageHeader sniff_webp(const std::string& b) {
  if (b.size() < 30) throw InputError("truncated WebP header");
  if (le32(b, 4) + 8 > b.size()) throw InputError("truncated WebP (file shorter than its header says)");
  const std::string chunk = b.substr(12, 4);
  if (chunk == "VP8X") {
    if (uint8_t(b[20]) & 0x02) throw InputError("animated WebP is not supported; save one frame as a still image");
    return {"webp", int(le24(b, 24)) + 1, int(le24(b, 27)) + 1, 1};
  }
  if (chunk == "VP8L") {
    const uint32_t bits = le32(b, 21);
    return {"webp", int(bits & 0x3FFF) + 1, int((bits >> 14) & 0x3FFF) + 1, 1};
  }
  if (chunk == "VP8 ") return {"webp", int(le16(b, 26) & 0x3FFF), int(le16(b, 28) & 0x3FFF), 1};
  throw InputError("WebP with an unknown first chunk");
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError("cannot read '" + path + "'");
  return ss.str();
}

cv::Mat to_8bit(const cv::Mat& raw) {
  cv::Mat img;
  if (raw.depth() == CV_8U)
    img = raw;
  else if (raw.depth() == CV_16U)
    raw.convertTo(img, CV_8U, 1.0 / 257.0);
  else if (raw.depth() == CV_32F || raw.depth() == CV_64F)
    raw.convertTo(img, CV_8U, 255.0);
  else
    raw.convertTo(img, CV_8U);
  return img;
}

// Transparent means blank paper.
cv::Mat composite_on_white(const cv::Mat& bgra) {
  cv::Mat bgr, alpha;
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
  cv::extractChannel(bgra, alpha, 3);
  cv::Mat f, a, a3;
  bgr.convertTo(f, CV_32FC3);
  alpha.convertTo(a, CV_32F, 1.0 / 255.0);
  cv::cvtColor(a, a3, cv::COLOR_GRAY2BGR);
  cv::Mat out = f.mul(a3) + (cv::Scalar::all(1.0) - a3) * 255.0;
  out.convertTo(bgr, CV_8UC3);
  return bgr;
}

}  // namespace

ImageHeader sniff_image_header(const std::string& b) {
  if (b.empty()) throw InputError("the file is empty");
  if (b.size() >= 8 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return sniff_png(b);
  if (b.size() >= 3 && uint8_t(b[0]) == 0xFF && uint8_t(b[1]) == 0xD8 && uint8_t(b[2]) == 0xFF) return sniff_jpeg(b);
  if (b.size() >= 2 && b.compare(0, 2, "BM") == 0) return sniff_bmp(b);
  if (b.size() >= 8 && (b.compare(0, 4, "II*\0", 4) == 0 || b.compare(0, 4, "MM\0*", 4) == 0)) return sniff_tiff(b);
  if (b.size() >= 12 && b.compare(0, 4, "RIFF") == 0 && b.compare(8, 4, "WEBP") == 0) return sniff_webp(b);
  if (b.size() >= 6 && (b.compare(0, 6, "GIF87a") == 0 || b.compare(0, 6, "GIF89a") == 0)) {
    throw InputError("GIF images are not supported (the image decoder here has none); convert it to PNG");
  }
  throw InputError("not a PNG, JPEG, BMP, TIFF or WebP image");
}

cv::Mat apply_exif_orientation(const cv::Mat& img, int orientation) {
  cv::Mat out;
  switch (orientation) {
    case 2: cv::flip(img, out, 1); break;
    case 3: cv::rotate(img, out, cv::ROTATE_180); break;
    case 4: cv::flip(img, out, 0); break;
    case 5: cv::transpose(img, out); break;
    case 6: cv::rotate(img, out, cv::ROTATE_90_CLOCKWISE); break;
    case 7:
      cv::transpose(img, out);
      cv::rotate(out, out, cv::ROTATE_180);
      break;
    case 8: cv::rotate(img, out, cv::ROTATE_90_COUNTERCLOCKWISE); break;
    default: out = img; break;
  }
  return out;
}

void write_image_file(const std::string& path, const cv::Mat& image) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  std::string bytes;
  if (ext == ".png")
    bytes = encode_png(image);
  else if (ext == ".jpg" || ext == ".jpeg")
    bytes = encode_jpeg(image, 95);
  else
    throw std::runtime_error("'" + path + "': images are written as .png or .jpg");
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

cv::Mat read_image_file(const std::string& path, const ImageReadOptions& options) {
  return decode_image_bytes(read_whole_file(path), path, options);
}

cv::Mat decode_image_bytes(const std::string& bytes, const std::string& path, const ImageReadOptions& options) {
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
  bool other_colours = false;
  cv::Mat raw = header.format == "png"    ? decode_png(bytes)
                : header.format == "jpeg" ? decode_jpeg(bytes, &other_colours)
                                          : cv::Mat();
  if (header.format != "png" && (header.format != "jpeg" || other_colours)) {
    try {
      raw = decode_with_opencv(bytes);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("'" + path + "': no decoder for " + header.format + " images: " + e.what());
    }
  }
  if (raw.empty())
    throw InputError("'" + path + "': the " + header.format + " data cannot be decoded (corrupt or truncated)");

  cv::Mat img = to_8bit(raw);
  cv::Mat bgr;
  switch (img.channels()) {
    case 1: cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR); break;
    case 3: bgr = img; break;
    case 4: bgr = composite_on_white(img); break;
    default: throw InputError("'" + path + "': unsupported channel count " + std::to_string(img.channels()));
  }
  bgr = apply_exif_orientation(bgr, header.orientation);
  if (options.color) return bgr;
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace aisketch
