// The decoder g: the encoder mirrored, nine 3×3 convolutions with reflection padding and three
// nearest-neighbour ×2 up-samplings, ReLU after all but the last. Its width follows the encoder's.
#pragma once

#include <array>
#include <map>
#include <string>

#include <torch/torch.h>

#include "vision/adain_model_data.hpp"

namespace aisketch {

class SketchDecoderImpl : public torch::nn::Module {
 public:
  // widths: the encoder's channels at relu1_1…relu4_1.
  explicit SketchDecoderImpl(const std::array<int, 4>& widths);
  torch::Tensor forward(const torch::Tensor& relu4_1);
  const std::array<int, 4>& widths() const { return widths_; }

 private:
  std::array<int, 4> widths_;
  torch::nn::Conv2d conv41{nullptr}, conv34{nullptr}, conv33{nullptr}, conv32{nullptr}, conv31{nullptr},
      conv22{nullptr}, conv21{nullptr}, conv12{nullptr}, conv11{nullptr};
};
TORCH_MODULE(SketchDecoder);

}  // namespace aisketch
