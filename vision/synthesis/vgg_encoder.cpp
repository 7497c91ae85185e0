#include "vision/synthesis/vgg_encoder.hpp"

#include <stdexcept>

#include <torch/torch.h>

#include "vision/safetensors_reader.hpp"

namespace aisketch {

namespace {

torch::Tensor to_tensor(const TensorData& t) {
  return torch::from_blob(const_cast<float*>(t.values.data()), t.shape, torch::kFloat32).clone();
}

struct Conv {
  torch::Tensor weight, bias;
  torch::Tensor operator()(const torch::Tensor& x, bool reflect_pad) const {
    namespace F = torch::nn::functional;
    const torch::Tensor in = reflect_pad ? F::pad(x, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReflect)) : x;
    return torch::conv2d(in, weight, bias);
  }
};

Conv load_conv(const SafetensorsFile& f, const std::string& name, int64_t kernel) {
  Conv c{to_tensor(f.at(name + ".weight")), to_tensor(f.at(name + ".bias"))};
  if (c.weight.dim() != 4 || c.weight.size(2) != kernel || c.weight.size(3) != kernel || c.bias.size(0) != c.weight.size(0))
    throw std::runtime_error("layer '" + name + "' has an unexpected shape");
  return c;
}

}  // namespace

struct VggEncoder::Impl {
  Conv conv0, conv11, conv12, conv21, conv22, conv31, conv32, conv33, conv34, conv41;

  std::array<torch::Tensor, 4> forward(const torch::Tensor& rgb) const {
    namespace F = torch::nn::functional;
    torch::NoGradGuard no_grad;
    auto relu = [](const torch::Tensor& t) { return torch::relu(t); };
    auto pool = [](const torch::Tensor& t) { return F::max_pool2d(t, F::MaxPool2dFuncOptions(2).stride(2)); };
    torch::Tensor x = conv0(rgb, false);
    const torch::Tensor r11 = relu(conv11(x, true));
    x = pool(relu(conv12(r11, true)));
    const torch::Tensor r21 = relu(conv21(x, true));
    x = pool(relu(conv22(r21, true)));
    const torch::Tensor r31 = relu(conv31(x, true));
    x = relu(conv32(r31, true));
    x = relu(conv33(x, true));
    x = pool(relu(conv34(x, true)));
    const torch::Tensor r41 = relu(conv41(x, true));
    return {r11, r21, r31, r41};
  }

  static torch::Tensor input(const cv::Mat& bgr) {
    if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("VggEncoder expects a non-empty 8-bit BGR image");
    if (bgr.cols < 16 || bgr.rows < 16) throw std::invalid_argument("VggEncoder needs an image of at least 16 x 16 pixels");
    cv::Mat f;
    bgr.convertTo(f, CV_32FC3, 1.0 / 255.0);
    torch::Tensor t = torch::from_blob(f.data, {1, f.rows, f.cols, 3}, torch::kFloat32).clone();
    return t.permute({0, 3, 1, 2}).flip({1}).contiguous();  // NHWC BGR → NCHW RGB
  }
};

VggEncoder::VggEncoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VggEncoder::VggEncoder(VggEncoder&&) noexcept = default;
VggEncoder& VggEncoder::operator=(VggEncoder&&) noexcept = default;
VggEncoder::~VggEncoder() = default;

VggEncoder VggEncoder::load(const std::string& path) {
  const SafetensorsFile f = read_safetensors(path);
  auto impl = std::make_unique<Impl>();
  impl->conv0 = load_conv(f, "conv0", 1);
  impl->conv11 = load_conv(f, "conv11", 3);
  impl->conv12 = load_conv(f, "conv12", 3);
  impl->conv21 = load_conv(f, "conv21", 3);
  impl->conv22 = load_conv(f, "conv22", 3);
  impl->conv31 = load_conv(f, "conv31", 3);
  impl->conv32 = load_conv(f, "conv32", 3);
  impl->conv33 = load_conv(f, "conv33", 3);
  impl->conv34 = load_conv(f, "conv34", 3);
  impl->conv41 = load_conv(f, "conv41", 3);
  const Conv* chain[] = {&impl->conv0, &impl->conv11, &impl->conv12, &impl->conv21, &impl->conv22, &impl->conv31,
                         &impl->conv32, &impl->conv33, &impl->conv34, &impl->conv41};
  if (impl->conv0.weight.size(1) != 3) throw std::runtime_error("'" + path + "': conv0 must take 3 input channels");
  for (std::size_t i = 1; i < std::size(chain); ++i)
    if (chain[i]->weight.size(1) != chain[i - 1]->weight.size(0))
      throw std::runtime_error("'" + path + "': layer widths do not chain at layer " + std::to_string(i));
  return VggEncoder(std::move(impl));
}

std::array<int, 4> VggEncoder::widths() const {
  return {int(impl_->conv11.weight.size(0)), int(impl_->conv21.weight.size(0)), int(impl_->conv31.weight.size(0)),
          int(impl_->conv41.weight.size(0))};
}

std::array<FeatureMoments, 4> VggEncoder::moments(const cv::Mat& bgr) const {
  const auto feats = impl_->forward(Impl::input(bgr));
  std::array<FeatureMoments, 4> out;
  for (std::size_t k = 0; k < 4; ++k) {
    const torch::Tensor flat = feats[k].squeeze(0).flatten(1);
    const torch::Tensor mean = flat.mean(1).contiguous(), sd = (flat.var(1, false) + 1e-5).sqrt().contiguous();
    out[k].mean.assign(mean.data_ptr<float>(), mean.data_ptr<float>() + mean.numel());
    out[k].stddev.assign(sd.data_ptr<float>(), sd.data_ptr<float>() + sd.numel());
  }
  return out;
}

cv::Mat VggEncoder::relu4_1(const cv::Mat& bgr) const {
  const torch::Tensor r = impl_->forward(Impl::input(bgr))[3].squeeze(0).flatten(1).contiguous();
  cv::Mat m(int(r.size(0)), int(r.size(1)), CV_32F);
  std::memcpy(m.data, r.data_ptr<float>(), sizeof(float) * size_t(r.numel()));
  return m;
}

}  // namespace aisketch
