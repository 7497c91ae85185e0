#include "tests/support/synthetic_sketches.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/imgproc.hpp>

namespace aisketch::testing {

namespace {

std::vector<cv::Point> bezier(cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d, int n = 40) {
  std::vector<cv::Point> out;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n, u = 1 - t;
    const cv::Point2d p = u * u * u * a + 3 * u * u * t * b + 3 * u * t * t * c + t * t * t * d;
    out.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
  }
  return out;
}

void curve(cv::Mat& img, cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d, int thickness) {
  cv::polylines(img, std::vector<std::vector<cv::Point>>{bezier(a, b, c, d)}, false, cv::Scalar(0), thickness,
                cv::LINE_AA);
}

}  // namespace

cv::Mat synthetic_portrait(int width, int height) {
  cv::Mat img(height, width, CV_8UC1, cv::Scalar(255));
  const double sx = width / 512.0, sy = height / 640.0;
  auto P = [&](double x, double y) { return cv::Point2d(x * sx, y * sy); };
  const int t = std::max(2, int(std::lround(3 * sx)));
  auto ellipse_arc = [&](double cx, double cy, double ax, double ay, double a0, double a1, int th) {
    cv::ellipse(img, cv::Point(int(cx * sx), int(cy * sy)), cv::Size(int(ax * sx), int(ay * sy)), 0, a0, a1,
                cv::Scalar(0), th, cv::LINE_AA);
  };
  // Face outline: jaw from ear to ear.
  ellipse_arc(256, 300, 130, 170, 0, 180, t);
  curve(img, P(126, 300), P(122, 250), P(128, 210), P(140, 180), t);
  curve(img, P(386, 300), P(390, 250), P(384, 210), P(372, 180), t);
  // Hair: an outline and strands.
  curve(img, P(118, 260), P(90, 120), P(200, 40), P(290, 60), t);
  curve(img, P(290, 60), P(380, 70), P(430, 150), P(394, 262), t);
  for (int k = 0; k < 9; ++k) {
    const double x0 = 150 + 25 * k;
    curve(img, P(x0, 80 + (k % 3) * 8), P(x0 + 30, 120), P(x0 - 10, 160), P(x0 + 20, 190 - (k % 2) * 15), t);
  }
  // Brows: solid marks.
  for (int side : {-1, 1}) {
    const double cx = 256 + side * 62;
    std::vector<cv::Point> brow;
    for (const auto& p : bezier(P(cx - 38, 232), P(cx - 15, 214), P(cx + 15, 214), P(cx + 38, 228), 20))
      brow.push_back(p);
    for (const auto& p : bezier(P(cx + 38, 236), P(cx + 15, 224), P(cx - 15, 224), P(cx - 38, 242), 20))
      brow.push_back(p);
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{brow}, cv::Scalar(0), cv::LINE_AA);
    // Eyes: lids and a dark pupil.
    curve(img, P(cx - 32, 268), P(cx - 12, 252), P(cx + 12, 252), P(cx + 32, 268), t);
    curve(img, P(cx - 28, 270), P(cx - 10, 280), P(cx + 10, 280), P(cx + 28, 270), std::max(1, t - 1));
    cv::circle(img, cv::Point(int(cx * sx), int(266 * sy)), int(9 * sx), cv::Scalar(0), cv::FILLED, cv::LINE_AA);
  }
  // Nose and mouth.
  curve(img, P(250, 280), P(244, 320), P(236, 345), P(246, 360), t);
  curve(img, P(236, 364), P(252, 372), P(266, 370), P(280, 360), t);
  curve(img, P(206, 408), P(236, 420), P(276, 420), P(306, 406), t);
  curve(img, P(222, 428), P(244, 440), P(270, 440), P(290, 428), std::max(1, t - 1));
  // Neck and shoulders.
  curve(img, P(200, 450), P(204, 500), P(200, 540), P(190, 570), t);
  curve(img, P(312, 450), P(308, 500), P(312, 540), P(322, 570), t);
  curve(img, P(190, 570), P(140, 585), P(70, 600), P(30, 636), t);
  curve(img, P(322, 570), P(372, 585), P(442, 600), P(482, 636), t);
  return img;
}

RandomDrawing random_line_drawing(uint32_t seed, cv::Size size, int strokes, int thickness) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.1 * size.width, 0.9 * size.width),
      uy(0.1 * size.height, 0.9 * size.height);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), step(8.0, 30.0);
  std::uniform_int_distribution<int> vertices(2, 6);
  RandomDrawing d;
  d.image = cv::Mat(size, CV_8UC1, cv::Scalar(255));
  for (int s = 0; s < strokes; ++s) {
    std::vector<cv::Point> line;
    cv::Point2d p(ux(rng), uy(rng));
    double heading = angle(rng);
    const int n = vertices(rng);
    for (int i = 0; i < n; ++i) {
      line.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
      heading += std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
      p += step(rng) * cv::Point2d(std::cos(heading), std::sin(heading));
      p.x = std::clamp(p.x, 2.0 * thickness, size.width - 2.0 * thickness);
      p.y = std::clamp(p.y, 2.0 * thickness, size.height - 2.0 * thickness);
    }
    cv::polylines(d.image, std::vector<std::vector<cv::Point>>{line}, false, cv::Scalar(0), thickness, cv::LINE_8);
    d.polylines.push_back(line);
  }
  return d;
}

}  // namespace aisketch::testing
