#include "vision/synthesis/brow_networks.hpp"

namespace aisketch {

namespace {

namespace F = torch::nn::functional;

torch::nn::Conv2d conv(int in, int out, int k, int stride, int pad) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, k).stride(stride).padding(pad));
}
torch::nn::InstanceNorm2d norm(int c) {
  return torch::nn::InstanceNorm2d(torch::nn::InstanceNorm2dOptions(c).affine(true));
}
torch::Tensor lrelu(const torch::Tensor& x) { return F::leaky_relu(x, F::LeakyReLUFuncOptions().negative_slope(0.2)); }
torch::Tensor up_to(const torch::Tensor& x, const torch::Tensor& like) {
  return F::interpolate(
      x, F::InterpolateFuncOptions().size(std::vector<int64_t>{like.size(2), like.size(3)}).mode(torch::kNearest));
}

}  // namespace

BrowGeneratorImpl::BrowGeneratorImpl(int c) : c_(c) {
  e1 = register_module("e1", conv(1, c, 4, 2, 1));
  e2 = register_module("e2", conv(c, 2 * c, 4, 2, 1));
  n2 = register_module("n2", norm(2 * c));
  e3 = register_module("e3", conv(2 * c, 4 * c, 4, 2, 1));
  n3 = register_module("n3", norm(4 * c));
  e4 = register_module("e4", conv(4 * c, 4 * c, 3, 1, 1));
  n4 = register_module("n4", norm(4 * c));
  d3 = register_module("d3", conv(8 * c, 2 * c, 3, 1, 1));
  m3 = register_module("m3", norm(2 * c));
  d2 = register_module("d2", conv(4 * c, c, 3, 1, 1));
  m2 = register_module("m2", norm(c));
  d1 = register_module("d1", conv(2 * c, c, 3, 1, 1));
  out = register_module("out", conv(c + 1, 1, 3, 1, 1));
}

torch::Tensor BrowGeneratorImpl::forward(const torch::Tensor& x) {
  const torch::Tensor a = lrelu(e1(x));      // H/2
  const torch::Tensor b = lrelu(n2(e2(a)));  // H/4
  const torch::Tensor c = lrelu(n3(e3(b)));  // H/8
  const torch::Tensor d = torch::relu(n4(e4(c)));
  torch::Tensor y = torch::relu(m3(d3(up_to(torch::cat({d, c}, 1), b))));
  y = torch::relu(m2(d2(up_to(torch::cat({y, b}, 1), a))));
  y = torch::relu(d1(up_to(torch::cat({y, a}, 1), x)));
  return torch::tanh(out(torch::cat({y, x}, 1)));
}

PatchDiscriminatorImpl::PatchDiscriminatorImpl(int c) {
  c1 = register_module("c1", conv(2, c, 4, 2, 1));
  c2 = register_module("c2", conv(c, 2 * c, 4, 2, 1));
  n2 = register_module("n2", norm(2 * c));
  c3 = register_module("c3", conv(2 * c, 4 * c, 4, 1, 1));
  n3 = register_module("n3", norm(4 * c));
  c4 = register_module("c4", conv(4 * c, 1, 4, 1, 1));
}

torch::Tensor PatchDiscriminatorImpl::forward(const torch::Tensor& photo, const torch::Tensor& sketch) {
  torch::Tensor x = lrelu(c1(torch::cat({photo, sketch}, 1)));
  x = lrelu(n2(c2(x)));
  x = lrelu(n3(c3(x)));
  return c4(x);
}

}  // namespace aisketch
