// Line drawings the project makes itself, for tests and the demo: no test depends on ../shared.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace aisketch::testing {

// A stylized portrait (face, hair, eyes with dark pupils, brows, nose, mouth, shoulders), black on white.
cv::Mat synthetic_portrait(int width = 512, int height = 640);

// Random polylines and circles of the given stroke width in pixels, black on white (CV_8UC1).
struct RandomDrawing {
  cv::Mat image;
  std::vector<std::vector<cv::Point>> polylines;  // what was drawn
};
RandomDrawing random_line_drawing(uint32_t seed, cv::Size size, int strokes, int thickness);

}  // namespace aisketch::testing
