// The trained local eyebrow network (data/models/eyebrow_pix2pix.safetensors) as the pipeline's
// BrowSketcher: each brow's patch is cut as in training, sketched, and scaled back to its box.
#pragma once

#include <memory>
#include <string>

#include "vision/brow_sketcher.hpp"

namespace aisketch {

class BrowSynthesizer : public BrowSketcher {
 public:
  static std::unique_ptr<BrowSynthesizer> load(const std::string& model_path);  // throws naming the file and tensor
  ~BrowSynthesizer() override;
  std::array<std::optional<LocalSketch>, 2> sketch_brows(const cv::Mat& aligned_bgr,
                                                         const FaceLandmarks& aligned_landmarks) const override;

 private:
  struct Impl;
  explicit BrowSynthesizer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
