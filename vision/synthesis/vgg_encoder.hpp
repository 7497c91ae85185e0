// The fixed VGG-19 encoder f of the synthesis network, up to relu4_1. Its width follows the weights:
// the distilled 16…128-channel encoder in ../shared/models or a full 64…512-channel VGG-19 with the
// same layer names (conv0, conv11 … conv41). libtorch stays behind this header.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

struct FeatureMoments {
  std::vector<float> mean, stddev;  // per channel
};

class VggEncoder {
 public:
  // Throws std::runtime_error when the file is missing, corrupt or lacks a layer.
  static VggEncoder load(const std::string& safetensors_path);
  VggEncoder(VggEncoder&&) noexcept;
  VggEncoder& operator=(VggEncoder&&) noexcept;
  ~VggEncoder();

  // Channels at relu1_1, relu2_1, relu3_1, relu4_1.
  std::array<int, 4> widths() const;
  // Per-channel mean and standard deviation at relu1_1…relu4_1 (AdaIN's style statistics) of a
  // BGR 8-bit image, fed as RGB in [0, 1].
  std::array<FeatureMoments, 4> moments(const cv::Mat& bgr) const;
  // relu4_1 as a CV_32F matrix of channels × (H/8 · W/8).
  cv::Mat relu4_1(const cv::Mat& bgr) const;

 private:
  struct Impl;
  explicit VggEncoder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
