// The AdaIN sketch model's losses, each on plain tensors so they can be tested alone:
// content ‖f(g(t)) − t‖₂, style (means and deviations at relu1_1…relu4_1), self-consistency
// ‖g(f(s)) − s‖₂, and compositional sparsity ‖M′ ⊙ (1 − g(t))‖₁.
#pragma once

#include <array>

#include <torch/torch.h>

namespace aisketch {

using Features = std::array<torch::Tensor, 4>;

// Mean squared error between the relu4_1 of the output and the AdaIN target t.
torch::Tensor content_loss(const torch::Tensor& output_relu4_1, const torch::Tensor& target);
// Sum over the four layers of the squared errors of the channel means and deviations.
torch::Tensor style_loss(const Features& output, const Features& style);
// Mean squared error of a sketch reconstructed from its own features.
torch::Tensor self_consistency_loss(const torch::Tensor& reconstruction, const torch::Tensor& sketch);
// Mean over pixels of M′ · |1 − gray(output)|; M′ is N×1×H×W in [0, 1] (all ones: global sparsity).
torch::Tensor sparsity_loss(const torch::Tensor& output, const torch::Tensor& mask);

}  // namespace aisketch
