#include "vision/synthesis/sketch_decoder.hpp"

#include <stdexcept>

#include "core/input_error.hpp"

namespace aisketch {

namespace {

torch::nn::Conv2d conv3(int in, int out) { return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3)); }

torch::Tensor pad(const torch::Tensor& x) {
  namespace F = torch::nn::functional;
  return F::pad(x, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReflect));
}

torch::Tensor up(const torch::Tensor& x) {
  namespace F = torch::nn::functional;
  return F::interpolate(x,
                        F::InterpolateFuncOptions().scale_factor(std::vector<double>{2.0, 2.0}).mode(torch::kNearest));
}

}  // namespace

SketchDecoderImpl::SketchDecoderImpl(const std::array<int, 4>& w) : widths_(w) {
  for (int c : w)
    if (c < 1) throw std::invalid_argument("decoder widths must be positive");
  conv41 = register_module("conv41", conv3(w[3], w[2]));
  conv34 = register_module("conv34", conv3(w[2], w[2]));
  conv33 = register_module("conv33", conv3(w[2], w[2]));
  conv32 = register_module("conv32", conv3(w[2], w[2]));
  conv31 = register_module("conv31", conv3(w[2], w[1]));
  conv22 = register_module("conv22", conv3(w[1], w[1]));
  conv21 = register_module("conv21", conv3(w[1], w[0]));
  conv12 = register_module("conv12", conv3(w[0], w[0]));
  conv11 = register_module("conv11", conv3(w[0], 3));
}

torch::Tensor SketchDecoderImpl::forward(const torch::Tensor& t) {
  torch::Tensor x = up(torch::relu(conv41(pad(t))));
  x = torch::relu(conv34(pad(x)));
  x = torch::relu(conv33(pad(x)));
  x = torch::relu(conv32(pad(x)));
  x = up(torch::relu(conv31(pad(x))));
  x = torch::relu(conv22(pad(x)));
  x = up(torch::relu(conv21(pad(x))));
  x = torch::relu(conv12(pad(x)));
  return conv11(pad(x));
}

}  // namespace aisketch
