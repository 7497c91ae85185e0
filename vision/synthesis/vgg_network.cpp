#include "vision/synthesis/vgg_network.hpp"

#include <stdexcept>

#include "core/input_error.hpp"
#include "vision/synthesis/torch_tensors.hpp"

namespace aisketch {

torch::Tensor VggNetwork::Conv::operator()(const torch::Tensor& x, bool reflect_pad) const {
  namespace F = torch::nn::functional;
  const torch::Tensor in = reflect_pad ? F::pad(x, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReflect)) : x;
  return torch::conv2d(in, weight, bias);
}

VggNetwork VggNetwork::load(const std::string& path) { return from(read_safetensors(path), "'" + path + "'"); }

VggNetwork VggNetwork::from(const SafetensorsFile& f, const std::string& what) {
  auto conv = [&](const std::string& name, int64_t kernel) {
    if (!f.tensors.count(name + ".weight") || !f.tensors.count(name + ".bias"))
      throw InputError(what + ": encoder layer '" + name + "' is missing");
    Conv c{torch_io::to_tensor(f.at(name + ".weight")), torch_io::to_tensor(f.at(name + ".bias"))};
    if (c.weight.dim() != 4 || c.weight.size(2) != kernel || c.weight.size(3) != kernel || c.bias.dim() != 1 ||
        c.bias.size(0) != c.weight.size(0))
      throw InputError(what + ": encoder layer '" + name + "' has an unexpected shape");
    return c;
  };
  VggNetwork n;
  n.conv0 = conv("conv0", 1);
  n.conv11 = conv("conv11", 3);
  n.conv12 = conv("conv12", 3);
  n.conv21 = conv("conv21", 3);
  n.conv22 = conv("conv22", 3);
  n.conv31 = conv("conv31", 3);
  n.conv32 = conv("conv32", 3);
  n.conv33 = conv("conv33", 3);
  n.conv34 = conv("conv34", 3);
  n.conv41 = conv("conv41", 3);
  const Conv* chain[] = {&n.conv0,  &n.conv11, &n.conv12, &n.conv21, &n.conv22,
                         &n.conv31, &n.conv32, &n.conv33, &n.conv34, &n.conv41};
  if (n.conv0.weight.size(1) != 3) throw InputError(what + ": conv0 must take 3 input channels");
  for (std::size_t i = 1; i < std::size(chain); ++i)
    if (chain[i]->weight.size(1) != chain[i - 1]->weight.size(0))
      throw InputError(what + ": encoder layer widths do not chain at layer " + std::to_string(i));
  return n;
}

std::array<torch::Tensor, 4> VggNetwork::features(const torch::Tensor& rgb) const {
  namespace F = torch::nn::functional;
  auto pool = [](const torch::Tensor& t) { return F::max_pool2d(t, F::MaxPool2dFuncOptions(2).stride(2)); };
  torch::Tensor x = conv0(rgb, false);
  const torch::Tensor r11 = torch::relu(conv11(x, true));
  x = pool(torch::relu(conv12(r11, true)));
  const torch::Tensor r21 = torch::relu(conv21(x, true));
  x = pool(torch::relu(conv22(r21, true)));
  const torch::Tensor r31 = torch::relu(conv31(x, true));
  x = torch::relu(conv32(r31, true));
  x = torch::relu(conv33(x, true));
  x = pool(torch::relu(conv34(x, true)));
  return {r11, r21, r31, torch::relu(conv41(x, true))};
}

std::array<int, 4> VggNetwork::widths() const {
  return {int(conv11.weight.size(0)), int(conv21.weight.size(0)), int(conv31.weight.size(0)),
          int(conv41.weight.size(0))};
}

}  // namespace aisketch
