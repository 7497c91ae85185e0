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
  if (output.dim() != 4 || mask.dim() != 4 || mask.size(1) != 1 || mask.size(0) != output.size(0) ||
      mask.size(2) != output.size(2) || mask.size(3) != output.size(3))
    throw std::invalid_argument("sparsity_loss: the mask must be N×1×H×W of the output's size");
  return (mask * (1.0 - output.mean(1, true)).abs()).mean();
}

torch::Tensor paired_loss(const torch::Tensor& output, const torch::Tensor& target_ink, const torch::Tensor& far,
                          int tolerance_px, double missed_weight) {
  const auto same = [&](const torch::Tensor& t) {
    return t.dim() == 4 && t.size(1) == 1 && t.size(0) == output.size(0) && t.size(2) == output.size(2) &&
           t.size(3) == output.size(3);
  };
  if (output.dim() != 4 || !same(target_ink) || !same(far) || tolerance_px < 0)
    throw std::invalid_argument("paired_loss: the target ink and far maps must be N×1×H×W of the output's size");
  if (!(missed_weight >= 0)) throw std::invalid_argument("paired_loss: the missed weight must be >= 0");
  namespace F = torch::nn::functional;
  const torch::Tensor ink = (1.0 - output.mean(1, true)).clamp(0.0, 1.0);
  const torch::Tensor covered =
      tolerance_px == 0
          ? ink
          : F::max_pool2d(ink, F::MaxPool2dFuncOptions(2 * tolerance_px + 1).stride(1).padding(tolerance_px));
  const std::vector<int64_t> per_image = {1, 2, 3};
  // A crop with little of the artist's ink must not turn a few stray pixels into a huge loss: the
  // share is of at least kPairedInkFloor of the crop.
  const torch::Tensor artist = target_ink.sum(per_image) + kPairedInkFloor * double(output.size(2) * output.size(3));
  const torch::Tensor stray = (ink * far).sum(per_image) / artist;
  const torch::Tensor missed = (target_ink * (1.0 - covered)).sum(per_image) / artist;
  return (stray + missed_weight * missed).mean();
}

}  // namespace aisketch
