// The AdaIN sketch model's losses, each on plain tensors so they can be tested alone:
// content ‖f(g(t)) − t‖₂, style (means and deviations at relu1_1…relu4_1), self-consistency
// ‖g(f(s)) − s‖₂, and compositional sparsity ‖M′ ⊙ (1 − g(t))‖₁; and, beyond the paper, agreement
// with an artist's sketch of the same photo where one is known (paired supervision).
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
// Agreement with an aligned artist's sketch that forgives a misregistration of a few pixels, as a
// share of the artist's ink plus kPairedInkFloor of the image (so a crop of blank paper stays
// bounded), averaged over the batch: our ink weighted by `far` (0 on and beside
// the artist's lines, rising to 1 at `tolerance_px` beyond; N×1×H×W), plus the artist's ink
// (`target_ink`, 1 on their lines, N×1×H×W) with none of ours within tolerance_px. Our ink is
// 1 − gray(output), clamped to [0, 1]. 0 for a perfect match; an empty output scores a little under 1
// (times `missed_weight`, the weight of the missed term against the stray one: above 1 leans the
// decoder toward recall).
inline constexpr double kPairedInkFloor = 0.02;
torch::Tensor paired_loss(const torch::Tensor& output, const torch::Tensor& target_ink, const torch::Tensor& far,
                          int tolerance_px, double missed_weight = 1.0);

}  // namespace aisketch
