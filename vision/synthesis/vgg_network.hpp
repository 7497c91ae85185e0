// The VGG-19 layers up to relu4_1 as a libtorch network with fixed weights: the encoder f and the
// loss network of the AdaIN model. Gradients flow to the input, never to the weights.
#pragma once

#include <array>
#include <string>

#include <torch/torch.h>

#include "vision/safetensors_reader.hpp"

namespace aisketch {

class VggNetwork {
 public:
  // Throws std::runtime_error naming the file and the missing or misshapen layer.
  static VggNetwork load(const std::string& safetensors_path);
  static VggNetwork from(const SafetensorsFile& f, const std::string& what);

  // relu1_1, relu2_1, relu3_1, relu4_1 of N×3×H×W RGB in [0, 1].
  std::array<torch::Tensor, 4> features(const torch::Tensor& rgb) const;
  torch::Tensor relu4_1(const torch::Tensor& rgb) const { return features(rgb)[3]; }
  std::array<int, 4> widths() const;

 private:
  struct Conv {
    torch::Tensor weight, bias;
    torch::Tensor operator()(const torch::Tensor& x, bool reflect_pad) const;
  };
  Conv conv0, conv11, conv12, conv21, conv22, conv31, conv32, conv33, conv34, conv41;
};

}  // namespace aisketch
