#include "vision/synthesis/synthesis_losses.hpp"

#include <stdexcept>

#include "vision/synthesis/adain.hpp"

namespace aisketch {

torch::Tensor content_loss(const torch::Tensor& output_relu4_1, const torch::Tensor& target) {
  return torch::mse_loss(output_relu4_1, target);
}

torch::Tensor style_loss(const Features& output, const Features& style) {
  torch::Tensor sum = torch::zeros({}, output[0].options());
  for (std::size_t k = 0; k < 4; ++k) {
    const Moments o = channel_moments(output[k]), s = channel_moments(style[k]);
    sum = sum + torch::mse_loss(o.mean, s.mean) + torch::mse_loss(o.stddev, s.stddev);
  }
  return sum;
}

torch::Tensor self_consistency_loss(const torch::Tensor& reconstruction, const torch::Tensor& sketch) {
  return torch::mse_loss(reconstruction, sketch);
}

torch::Tensor sparsity_loss(const torch::Tensor& output, const torch::Tensor& mask) {
  if (output.dim() != 4 || mask.dim() != 4 || mask.size(1) != 1 || mask.size(0) != output.size(0) || mask.size(2) != output.size(2) ||
      mask.size(3) != output.size(3))
    throw std::invalid_argument("sparsity_loss: the mask must be N×1×H×W of the output's size");
  return (mask * (1.0 - output.mean(1, true)).abs()).mean();
}

}  // namespace aisketch
