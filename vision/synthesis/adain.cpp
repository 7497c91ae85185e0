#include "vision/synthesis/adain.hpp"

#include <stdexcept>

namespace aisketch {

Moments channel_moments(const torch::Tensor& x) {
  if (x.dim() != 4) throw std::invalid_argument("channel_moments expects N×C×H×W");
  const torch::Tensor flat = x.flatten(2);
  const torch::Tensor mean = flat.mean(2, true).unsqueeze(3);
  const torch::Tensor var = flat.var(2, false, true).unsqueeze(3);
  return {mean, (var + kMomentEps).sqrt()};
}

torch::Tensor adain(const torch::Tensor& content, const Moments& style) {
  const Moments c = channel_moments(content);
  return (content - c.mean) / c.stddev * style.stddev + style.mean;
}

torch::Tensor adain(const torch::Tensor& content, const Moments& style, double alpha) {
  const torch::Tensor t = adain(content, style);
  return alpha >= 1 ? t : alpha * t + (1 - alpha) * content;
}

}  // namespace aisketch
