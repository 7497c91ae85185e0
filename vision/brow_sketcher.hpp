// The local eyebrow synthesis hook of the portrait pipeline: given the aligned photo and its landmarks,
// a sketch of each brow (or none). The pix2pix network in synthesis/ implements it.
#pragma once

#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"
#include "vision/sketch_postprocess.hpp"

namespace aisketch {

class BrowSketcher {
 public:
  virtual ~BrowSketcher() = default;
  virtual std::array<std::optional<LocalSketch>, 2> sketch_brows(const cv::Mat& aligned_bgr,
                                                                 const FaceLandmarks& aligned_landmarks) const = 0;
};

}  // namespace aisketch
