// The paper's post-processing of a synthesized sketch: local brows pasted in, eyeball renewal, and
// style fusion (the hair of a second sketch). Binarization and speck removal are core/ink_mask.hpp's.
#pragma once

#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

// A sketch of one region synthesized on its own (the local eyebrow network's output).
struct LocalSketch {
  cv::Rect region;      // where it goes in the global sketch
  cv::Mat sketch;       // gray, region-sized
  bool filled = false;  // pasted as drawn (a filled brow), not thinned to its centre lines
};

// Replaces the brow regions (classes first/second brow, slightly grown) of the global sketch with the
// local brow sketches, thinned first unless `filled`. Brows without a local sketch are kept as they are.
cv::Mat replace_brows(const cv::Mat& sketch, const cv::Mat& classes,
                      const std::array<std::optional<LocalSketch>, 2>& brows);

// An open eye that synthesis filled with ink (more than fill_limit of the eye's polygon, landmarks
// 36–41 and 42–47) is redrawn as the paper draws eyes: its ink is cleared, the upper and lower lids
// are drawn along the landmarks, and a pupil goes in the middle. Returns how many eyes were redrawn.
int open_filled_eyes(cv::Mat& sketch, const FaceLandmarks& landmarks, double fill_limit = 0.7);

// Draws a black spot at each open eye whose centre is blank, as the paper's eyeball renewal.
// Returns how many spots were drawn.
int renew_eyeballs(cv::Mat& sketch, const FaceLandmarks& landmarks);

// The person (every class of `classes` but the background) at `size`, grown by grow_px: CV_8UC1,
// 255 on the person.
cv::Mat grown_person_mask(const cv::Mat& classes, cv::Size size, int grow_px);

// Ink strokes that lie beside the person, not on them: 8-connected ink components with more than
// `outside_share` of their pixels outside the person (every class of `classes` but the background)
// grown by grow_px. They are the edges and texture of a backdrop kept as photographed. Returns how
// many components were dropped.
int drop_background_ink(cv::Mat& sketch, const cv::Mat& classes, int grow_px = 10, double outside_share = 0.9);

// Short dashes in the texture of a region (the knit or print of clothes, the strands of hair): 8-connected
// ink components no longer than max_extent_px on either side of their bounding box, with more than
// `inside_share` of their pixels in `region` (255 there, any size: resized to the sketch's). The
// paper draws such regions by their outlines and a few long strokes. Returns how many were dropped.
int drop_texture_dashes(cv::Mat& sketch, const cv::Mat& region, int max_extent_px, double inside_share = 0.5);

// Ink where the aligned crop lies beyond the photo (`outside`, 255 there, from align_face): what is
// drawn there was never photographed. Returns how many ink pixels were cleared.
int drop_ink_outside_photo(cv::Mat& sketch, const cv::Mat& outside);

// The hair region of `base` replaced by that of `hair_style` (same size).
cv::Mat fuse_hair_style(const cv::Mat& base, const cv::Mat& hair_style, const cv::Mat& classes);

}  // namespace aisketch
