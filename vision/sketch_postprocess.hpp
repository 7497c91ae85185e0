// The paper's post-processing of a synthesized sketch: binarization, local brows pasted in, eyeball
// renewal, and style fusion (the hair of a second sketch).
#pragma once

#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

// CV_8UC1 with 0 (ink) where gray < threshold · 255 and 255 (paper) elsewhere.
cv::Mat binarize_sketch(const cv::Mat& gray, double threshold = 0.5);

// Drops ink components (8-connected, 0 = ink) of fewer than min_area pixels: the decoder's dust, which only
// costs pen lifts. Returns how many were dropped.
int remove_sketch_specks(cv::Mat& sketch, int min_area);

// A sketch of one region synthesized on its own (the local eyebrow network's output).
struct LocalSketch {
  cv::Rect region;  // where it goes in the global sketch
  cv::Mat sketch;   // gray, region-sized
};

// Replaces the brow regions (classes first/second brow, slightly grown) of the global sketch with the
// local brow sketches, thinned first. Brows without a local sketch are kept as they are.
cv::Mat replace_brows(const cv::Mat& sketch, const cv::Mat& classes, const std::array<std::optional<LocalSketch>, 2>& brows);

// Draws a black spot at each open eye whose centre is blank, as the paper's eyeball renewal.
// Returns how many spots were drawn.
int renew_eyeballs(cv::Mat& sketch, const FaceLandmarks& landmarks);

// The hair region of `base` replaced by that of `hair_style` (same size).
cv::Mat fuse_hair_style(const cv::Mat& base, const cv::Mat& hair_style, const cv::Mat& classes);

}  // namespace aisketch
