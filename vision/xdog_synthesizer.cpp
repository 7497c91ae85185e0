#include "core/ink_mask.hpp"
#include "vision/xdog_synthesizer.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vision/structure_tensor.hpp"

namespace aisketch {

namespace {

float bilinear(const cv::Mat& img, float x, float y) {
  x = std::clamp(x, 0.0f, float(img.cols - 1));
  y = std::clamp(y, 0.0f, float(img.rows - 1));
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, img.cols - 1), y1 = std::min(y0 + 1, img.rows - 1);
  const float fx = x - float(x0), fy = y - float(y0);
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y1);
  return (r0[x0] * (1 - fx) + r0[x1] * fx) * (1 - fy) + (r1[x0] * (1 - fx) + r1[x1] * fx) * fy;
}

// Unit gradient direction per pixel from the smoothed structure tensor (the edge tangent is its normal).
void gradient_flow(const cv::Mat& gray, double sigma, cv::Mat& gx_out, cv::Mat& gy_out) {
  const StructureTensor t = structure_tensor(gray, sigma);
  const cv::Mat &e = t.xx, &f = t.xy, &g = t.yy;
  gx_out.create(gray.size(), CV_32F);
  gy_out.create(gray.size(), CV_32F);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      const float E = e.at<float>(y, x), F = f.at<float>(y, x), G = g.at<float>(y, x);
      const float l1 = 0.5f * (E + G + std::sqrt((E - G) * (E - G) + 4 * F * F));
      float vx = F, vy = l1 - E;
      if (std::abs(E - G) < 1e-12f && std::abs(F) < 1e-12f)
        vx = 1, vy = 0;
      else if (vx * vx + vy * vy < 1e-20f)
        vx = l1 - G, vy = F;
      const float n = std::sqrt(vx * vx + vy * vy);
      gx_out.at<float>(y, x) = n > 0 ? vx / n : 1.0f;
      gy_out.at<float>(y, x) = n > 0 ? vy / n : 0.0f;
    }
  }
}

std::vector<float> gaussian_kernel(double sigma, int half) {
  std::vector<float> w(std::size_t(2 * half + 1));
  double sum = 0;
  for (int i = -half; i <= half; ++i) sum += w[std::size_t(i + half)] = float(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (auto& v : w) v = float(v / sum);
  return w;
}

}  // namespace

XdogSynthesizer::XdogSynthesizer()
    : styles_{{"fine", 1.0, 1.6, 0.99, 3.0, 3.0, 0.008, 60.0, 0.0, 16, 2.0},
              {"bold", 1.5, 1.6, 0.99, 4.0, 3.0, 0.006, 60.0, 0.0, 24, 2.0},
              {"sparse", 1.3, 1.6, 0.99, 5.0, 3.0, 0.014, 60.0, 0.0, 30, 2.0}} {}

std::string XdogSynthesizer::style_name(int style) const {
  if (style < 0 || style >= style_count()) throw std::out_of_range("xdog has no style " + std::to_string(style));
  return styles_[std::size_t(style)].name;
}

cv::Mat XdogSynthesizer::synthesize(const cv::Mat& bgr, int style) const {
  const XdogStyle& s = styles_.at(std::size_t(style));
  cv::Mat gray8, gray;
  if (bgr.channels() == 3)
    cv::cvtColor(bgr, gray8, cv::COLOR_BGR2GRAY);
  else
    gray8 = bgr;
  // Local contrast first, so faint features (a lip line, a nose wing) respond like strong ones.
  cv::Mat equalized;
  if (s.clahe_clip > 0)
    cv::createCLAHE(s.clahe_clip, cv::Size(8, 8))->apply(gray8, equalized);
  else
    equalized = gray8;
  equalized.convertTo(gray, CV_32F, 1.0 / 255.0);
  // Scales are given for a 512 px wide portrait.
  const double unit = std::max(0.25, gray.cols / 512.0);
  cv::GaussianBlur(gray, gray, {0, 0}, 0.6 * unit);

  cv::Mat nx, ny;
  gradient_flow(gray, s.tensor_sigma * unit, nx, ny);

  // 1. Difference of Gaussians across the edge (along the gradient).
  const double sc = s.sigma_c * unit, ss = s.k * sc;
  const int half = int(std::ceil(3 * ss));
  const std::vector<float> gc = gaussian_kernel(sc, half), gs = gaussian_kernel(ss, half);
  cv::Mat across(gray.size(), CV_32F);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      const float dx = nx.at<float>(y, x), dy = ny.at<float>(y, x);
      float acc = 0;
      for (int i = -half; i <= half; ++i) {
        const float v = bilinear(gray, float(x) + dx * float(i), float(y) + dy * float(i));
        acc += v * (gc[std::size_t(i + half)] - float(s.tau) * gs[std::size_t(i + half)]);
      }
      across.at<float>(y, x) = acc;
    }
  }

  // 2. Smoothing along the flow (the edge tangent), following it as it bends.
  const double sm = s.sigma_m * unit;
  const int steps = int(std::ceil(2.5 * sm));
  const std::vector<float> gm = gaussian_kernel(sm, steps);
  cv::Mat response(gray.size(), CV_32F);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      float acc = gm[std::size_t(steps)] * across.at<float>(y, x);
      for (int dir : {-1, 1}) {
        float px = float(x), py = float(y);
        float tx = -ny.at<float>(y, x) * float(dir), ty = nx.at<float>(y, x) * float(dir);
        for (int i = 1; i <= steps; ++i) {
          px += tx;
          py += ty;
          if (px < 0 || py < 0 || px > float(gray.cols - 1) || py > float(gray.rows - 1)) break;
          acc += gm[std::size_t(steps + i)] * bilinear(across, px, py);
          const int qx = int(px + 0.5f), qy = int(py + 0.5f);
          float ux = -ny.at<float>(qy, qx), uy = nx.at<float>(qy, qx);
          if (ux * tx + uy * ty < 0) ux = -ux, uy = -uy;
          tx = ux, ty = uy;
        }
      }
      response.at<float>(y, x) = acc;
    }
  }

  // 3. Soft threshold, binarize, then drop specks. Negative response is the dark side of an edge.
  cv::Mat ink(gray.size(), CV_8UC1);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      const float e = -response.at<float>(y, x) - float(s.threshold);
      const float tone = e > 0 ? 1.0f - std::tanh(float(s.phi) * e) : 1.0f;
      ink.at<uchar>(y, x) = tone < 0.5f ? 255 : 0;
    }
  }
  if (s.dark_fill > 0) {
    cv::Mat smooth, dark;
    cv::GaussianBlur(gray, smooth, {0, 0}, 2.0 * unit);
    cv::compare(smooth, s.dark_fill, dark, cv::CMP_LT);
    ink |= dark;
  }
  remove_ink_specks(ink, std::max(1, int(s.min_area_px * unit * unit)));
  return sketch_picture(ink);
}

}  // namespace aisketch
