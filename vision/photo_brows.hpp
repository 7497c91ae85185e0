// Brows as the paper's sketches draw them: a filled dark shape, taken from the photo itself. Inside
// each parsed brow band (landmark_parser.hpp's, which reaches a little beyond the brow), the brow is
// the hair darker than the skin around it: the band's pixels are split in two by Otsu's threshold on
// their gray level, the dark side is cleaned (opened, closed, its edge smoothed) and only the part
// along the brow's landmarks is kept. A band where the split is not a brow (too little contrast, or
// the dark side nearly all or nearly none of the band: bangs, glasses, a shadow, a fair brow) gives
// no brow, and the brow stays as the global synthesizer drew it. Units: aligned-photo pixels.
#pragma once

#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"
#include "vision/sketch_postprocess.hpp"

namespace aisketch {

struct PhotoBrowOptions {
  double min_contrast = 20.0;  // gray levels between the band's light and dark sides
  double min_share = 0.12;     // the dark side's share of the band: below, no brow was found
  double max_share = 0.80;     // above, the band is hair, a frame or a shadow, not a brow
  double max_reach = 0.22;     // farthest from the landmark line, in brow widths
  double edge_sigma_px = 1.5;  // smoothing of the brow's outline
};

// One filled sketch (0 ink, 255 paper) per brow (first, second) where one is found: its box is the
// brow band's bounding box.
std::array<std::optional<LocalSketch>, 2> photo_brows(const cv::Mat& aligned_bgr, const cv::Mat& classes,
                                                      const FaceLandmarks& aligned_landmarks,
                                                      const PhotoBrowOptions& options = {});

}  // namespace aisketch
