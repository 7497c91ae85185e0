// Adaptive instance normalization: t = σ(s)·(x − μ(x))/σ(x) + μ(s), per sample and channel.
#pragma once

#include <torch/torch.h>

#include "vision/adain_options.hpp"

namespace aisketch {

struct Moments {
  torch::Tensor mean, stddev;  // N×C×1×1
};

// Per-sample, per-channel mean and standard deviation (biased variance + eps, under the root) of N×C×H×W.
Moments channel_moments(const torch::Tensor& x);
torch::Tensor adain(const torch::Tensor& content, const Moments& style);
// The content features blended with their own statistics: alpha 1 is full style, 0 keeps the content.
torch::Tensor adain(const torch::Tensor& content, const Moments& style, double alpha);

}  // namespace aisketch
