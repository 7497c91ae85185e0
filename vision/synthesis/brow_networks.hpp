// The local eyebrow networks of pix2pix sized for 60×60 patches: a three-level U-Net generator
// (photo patch in [−1, 1] → sketch patch in [−1, 1]) and a PatchGAN discriminator over (photo, sketch).
#pragma once

#include <torch/torch.h>

namespace aisketch {

class BrowGeneratorImpl : public torch::nn::Module {
 public:
  explicit BrowGeneratorImpl(int base_channels);
  torch::Tensor forward(const torch::Tensor& photo);  // N×1×H×W, H and W any size ≥ 8
  int base_channels() const { return c_; }

 private:
  int c_;
  torch::nn::Conv2d e1{nullptr}, e2{nullptr}, e3{nullptr}, e4{nullptr}, d3{nullptr}, d2{nullptr}, d1{nullptr},
      out{nullptr};
  torch::nn::InstanceNorm2d n2{nullptr}, n3{nullptr}, n4{nullptr}, m3{nullptr}, m2{nullptr};
};
TORCH_MODULE(BrowGenerator);

class PatchDiscriminatorImpl : public torch::nn::Module {
 public:
  explicit PatchDiscriminatorImpl(int base_channels);
  torch::Tensor forward(const torch::Tensor& photo, const torch::Tensor& sketch);  // logits, one per patch

 private:
  torch::nn::Conv2d c1{nullptr}, c2{nullptr}, c3{nullptr}, c4{nullptr};
  torch::nn::InstanceNorm2d n2{nullptr}, n3{nullptr};
};
TORCH_MODULE(PatchDiscriminator);

}  // namespace aisketch
