// overview.png: the aligned photo, the line portrait and the planned drawing side by side, each
// captioned, the drawing with its time on the arm. The picture `scripts/demo` ends with and the README
// opens with. Pixels in, pixels out: every panel is scaled to the same height (px).
#pragma once

#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

namespace aisketch {

struct OverviewPanel {
  cv::Mat image;  // 8-bit gray or BGR
  std::string caption;
};

constexpr int kOverviewPanelHeight = 420;

// BGR image, panels left to right with a caption strip under each; panels without pixels are skipped.
cv::Mat overview_figure(const std::vector<OverviewPanel>& panels, int panel_height = kOverviewPanelHeight);

// "45.2 s on the arm (firmware 4.10)" from report.json, or the planned time where the firmware model
// does not cover the profile's dialect.
std::string arm_time_caption(const nlohmann::json& report);

}  // namespace aisketch
