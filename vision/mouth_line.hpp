// The mouth as the paper's sketches draw a closed one: one bold line where the lips meet, corner to
// corner. The synthesized sketch draws that line as the outline of a dark band (two thin lines a few
// pixels apart, closed at the corners), which reads as a slit and costs a stroke loop; the artists'
// line is single and solid. Along the lips' meeting line (landmarks 48, the midpoints of the inner lips
// 61–67, 62–66, 63–65, and 54), synthesis's ink within a band is cleared and the line drawn through
// them as a smooth curve. An open mouth (teeth, a gap between the inner lips) and the rest of the lips
// keep what synthesis drew. Units: aligned-photo pixels.
#pragma once

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

struct MouthLineOptions {
  double line_width = 1.0 / 30;  // the line's width, in mouth widths (corner to corner)
  double band = 0.075;           // synthesis's ink within this of the line is cleared, in mouth widths
  double max_opening = 0.10;     // inner lips farther apart than this (mouth widths) count as open
  double min_width_px = 16.0;    // smaller mouths keep their synthesized drawing
};

// Draws the line into `sketch` (CV_8UC1, 0 ink, 255 paper); false (nothing changed) for an open or
// tiny mouth.
bool draw_mouth_line(cv::Mat& sketch, const FaceLandmarks& landmarks, const MouthLineOptions& options = {});

}  // namespace aisketch
