#include "apps/pipeline/overview_figure.hpp"

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace aisketch {

namespace {

constexpr int kGap = 12;      // px between panels and around the figure
constexpr int kCaption = 44;  // px of caption strip under each panel

cv::Mat as_bgr(const cv::Mat& img) {
  cv::Mat out;
  if (img.channels() == 1)
    cv::cvtColor(img, out, cv::COLOR_GRAY2BGR);
  else if (img.channels() == 4)
    cv::cvtColor(img, out, cv::COLOR_BGRA2BGR);
  else
    out = img;
  if (out.depth() != CV_8U) out.convertTo(out, CV_8U);
  return out;
}

}  // namespace

cv::Mat overview_figure(const std::vector<OverviewPanel>& panels, int panel_height) {
  std::vector<cv::Mat> scaled;
  std::vector<std::string> captions;
  int width = kGap;
  for (const OverviewPanel& p : panels) {
    if (p.image.empty()) continue;
    cv::Mat s;
    const double k = double(panel_height) / p.image.rows;
    cv::resize(as_bgr(p.image), s, {std::max(1, int(std::lround(p.image.cols * k))), panel_height}, 0, 0,
               k < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    width += s.cols + kGap;
    scaled.push_back(s);
    captions.push_back(p.caption);
  }
  cv::Mat fig(panel_height + kCaption + 2 * kGap, std::max(width, 2 * kGap), CV_8UC3, cv::Scalar(255, 255, 255));
  int x = kGap;
  for (std::size_t i = 0; i < scaled.size(); ++i) {
    scaled[i].copyTo(fig(cv::Rect(x, kGap, scaled[i].cols, scaled[i].rows)));
    cv::rectangle(fig, cv::Rect(x - 1, kGap - 1, scaled[i].cols + 2, scaled[i].rows + 2), cv::Scalar(200, 200, 200), 1);
    // The caption shrinks until it fits its panel's width.
    double font = 0.6;
    int baseline = 0;
    cv::Size size = cv::getTextSize(captions[i], cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    while (size.width > scaled[i].cols && font > 0.3) {
      font -= 0.05;
      size = cv::getTextSize(captions[i], cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    }
    const cv::Point at(x + std::max(0, (scaled[i].cols - size.width) / 2),
                       kGap + panel_height + (kCaption + size.height) / 2);
    cv::putText(fig, captions[i], at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    x += scaled[i].cols + kGap;
  }
  return fig;
}

std::string arm_time_caption(const nlohmann::json& report) {
  char buf[96];
  const auto& t = report.at("time_s");
  if (t.value("on_arm_clock", "") == "firmware")
    std::snprintf(buf, sizeof buf, "drawing: %.1f s on the arm (firmware 4.10)", t.at("on_arm").get<double>());
  else
    std::snprintf(buf, sizeof buf, "drawing: %.1f s planned", t.at("planned").get<double>());
  return buf;
}

}  // namespace aisketch
