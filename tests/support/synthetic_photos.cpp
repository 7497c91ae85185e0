#include "tests/support/synthetic_photos.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aisketch::testing {

SyntheticFace synthetic_face(double scale, uint32_t seed) {
  const int W = 512, H = 640;
  cv::Mat img(H, W, CV_32FC3), person = cv::Mat::zeros(H, W, CV_8UC1);
  for (int y = 0; y < H; ++y) {
    const float g = 0.78f - 0.15f * float(y) / float(H);
    img.row(y).setTo(cv::Scalar(g * 0.95, g * 0.92, g * 0.85));
  }
  const cv::Scalar skin(0.55, 0.66, 0.86), skin_dark(0.42, 0.52, 0.72), hair(0.10, 0.12, 0.16), shirt(0.55, 0.30, 0.20);
  const double cx = W / 2.0, ey = 249, ed = 118;
  auto both = [&](auto draw) {
    draw(img);
    draw(person);
  };
  // Shoulders, neck, hair behind the head, the face, ears, fringe: each also paints the silhouette.
  both([&](cv::Mat& m) {
    cv::ellipse(m, {int(cx), H + 40}, {230, 170}, 0, 180, 360, m.type() == CV_8UC1 ? cv::Scalar(255) : shirt, -1,
                cv::LINE_AA);
  });
  both([&](cv::Mat& m) {
    cv::rectangle(m, cv::Rect(int(cx - 52), int(ey + 150), 104, 150), m.type() == CV_8UC1 ? cv::Scalar(255) : skin_dark,
                  -1);
  });
  both([&](cv::Mat& m) {
    cv::ellipse(m, {int(cx), int(ey - 10)}, {165, 200}, 0, 0, 360, m.type() == CV_8UC1 ? cv::Scalar(255) : hair, -1,
                cv::LINE_AA);
  });
  std::vector<cv::Point> face;
  for (int a = 0; a <= 360; a += 3) {
    const double t = a * CV_PI / 180, st = std::sin(t);
    const double ry = st > 0 ? 185 : 170, narrow = st > 0 ? 1 - 0.25 * st * st : 1;
    face.push_back({int(cx + 128 * std::cos(t) * narrow), int(ey + 15 + ry * st)});
  }
  both([&](cv::Mat& m) {
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{face}, m.type() == CV_8UC1 ? cv::Scalar(255) : skin,
                 cv::LINE_AA);
  });
  for (int s : {-1, 1})
    both([&](cv::Mat& m) {
      cv::ellipse(m, {int(cx + s * 128), int(ey + 25)}, {16, 34}, 0, 0, 360,
                  m.type() == CV_8UC1 ? cv::Scalar(255) : skin_dark, -1, cv::LINE_AA);
    });
  cv::ellipse(img, {int(cx), int(ey - 95)}, {135, 70}, 0, 180, 360, hair, -1, cv::LINE_AA);
  cv::ellipse(img, {int(cx - 60), int(ey - 110)}, {90, 45}, 15, 0, 360, hair, -1, cv::LINE_AA);
  cv::ellipse(person, {int(cx - 60), int(ey - 110)}, {90, 45}, 15, 0, 360, cv::Scalar(255), -1, cv::LINE_AA);
  for (int s : {-1, 1}) {
    const double ex = cx + s * ed / 2;
    cv::ellipse(img, {int(ex), int(ey - 4)}, {34, 18}, 0, 0, 360, skin_dark, -1, cv::LINE_AA);
    cv::ellipse(img, {int(ex), int(ey)}, {24, 11}, 0, 0, 360, cv::Scalar(0.92, 0.93, 0.95), -1, cv::LINE_AA);
    cv::circle(img, {int(ex), int(ey)}, 10, cv::Scalar(0.25, 0.30, 0.35), -1, cv::LINE_AA);
    cv::circle(img, {int(ex), int(ey)}, 5, cv::Scalar(0.04, 0.04, 0.04), -1, cv::LINE_AA);
    cv::ellipse(img, {int(ex), int(ey)}, {24, 11}, 0, 180, 360, cv::Scalar(0.1, 0.1, 0.1), 3, cv::LINE_AA);
    cv::ellipse(img, {int(ex), int(ey - 22)}, {32, 14}, 0, 200, 340, hair, 7, cv::LINE_AA);
  }
  cv::line(img, {int(cx - 8), int(ey + 10)}, {int(cx - 12), int(ey + 62)}, skin_dark, 5, cv::LINE_AA);
  cv::ellipse(img, {int(cx), int(ey + 72)}, {22, 10}, 0, 0, 180, skin_dark, 6, cv::LINE_AA);
  for (int s : {-1, 1})
    cv::circle(img, {int(cx + s * 12), int(ey + 72)}, 4, cv::Scalar(0.2, 0.25, 0.35), -1, cv::LINE_AA);
  cv::ellipse(img, {int(cx), int(ey + 117)}, {40, 9}, 0, 180, 360, cv::Scalar(0.30, 0.30, 0.70), -1, cv::LINE_AA);
  cv::ellipse(img, {int(cx), int(ey + 117)}, {38, 13}, 0, 0, 180, cv::Scalar(0.35, 0.35, 0.75), -1, cv::LINE_AA);
  cv::line(img, {int(cx - 40), int(ey + 117)}, {int(cx + 40), int(ey + 117)}, cv::Scalar(0.15, 0.15, 0.35), 3,
           cv::LINE_AA);
  // Light from the left, a soft lens and sensor noise.
  cv::Mat shade(H, W, CV_32F);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) shade.at<float>(y, x) = 1.0f - 0.18f * float(std::max(0.0, (x - cx) / 150.0));
  }
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  for (auto& c : ch) c = c.mul(shade);
  cv::merge(ch, img);
  cv::GaussianBlur(img, img, {0, 0}, 1.6);
  cv::Mat noise(H, W, CV_32FC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.015);
  img += noise;

  SyntheticFace f;
  img.convertTo(f.photo, CV_8UC3, 255);
  cv::threshold(person, f.person, 127, 255, cv::THRESH_BINARY);
  f.first_eye = {cx - ed / 2, ey};
  f.second_eye = {cx + ed / 2, ey};
  if (scale != 1.0) {
    cv::resize(f.photo, f.photo, {}, scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::resize(f.person, f.person, f.photo.size(), 0, 0, cv::INTER_NEAREST);
    f.first_eye *= scale;
    f.second_eye *= scale;
  }
  return f;
}

}  // namespace aisketch::testing
