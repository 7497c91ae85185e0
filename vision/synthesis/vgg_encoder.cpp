#include "vision/synthesis/vgg_encoder.hpp"

#include <cstring>
#include <stdexcept>

#include "vision/synthesis/adain.hpp"
#include "vision/synthesis/torch_tensors.hpp"
#include "vision/synthesis/vgg_network.hpp"

namespace aisketch {

struct VggEncoder::Impl {
  VggNetwork net;

  std::array<torch::Tensor, 4> forward(const cv::Mat& bgr) const {
    if (bgr.empty() || bgr.type() != CV_8UC3)
      throw std::invalid_argument("VggEncoder expects a non-empty 8-bit BGR image");
    if (bgr.cols < 16 || bgr.rows < 16)
      throw std::invalid_argument("VggEncoder needs an image of at least 16 x 16 pixels");
    torch::NoGradGuard no_grad;
    return net.features(torch_io::image_tensor(bgr));
  }
};

VggEncoder::VggEncoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VggEncoder::VggEncoder(VggEncoder&&) noexcept = default;
VggEncoder& VggEncoder::operator=(VggEncoder&&) noexcept = default;
VggEncoder::~VggEncoder() = default;

VggEncoder VggEncoder::load(const std::string& path) {
  return VggEncoder(std::make_unique<Impl>(Impl{VggNetwork::load(path)}));
}

std::array<int, 4> VggEncoder::widths() const { return impl_->net.widths(); }

std::array<FeatureMoments, 4> VggEncoder::moments(const cv::Mat& bgr) const {
  const auto feats = impl_->forward(bgr);
  std::array<FeatureMoments, 4> out;
  for (std::size_t k = 0; k < 4; ++k) {
    const Moments m = channel_moments(feats[k]);
    const torch::Tensor mean = m.mean.flatten().contiguous(), sd = m.stddev.flatten().contiguous();
    out[k].mean.assign(mean.data_ptr<float>(), mean.data_ptr<float>() + mean.numel());
    out[k].stddev.assign(sd.data_ptr<float>(), sd.data_ptr<float>() + sd.numel());
  }
  return out;
}

cv::Mat VggEncoder::relu4_1(const cv::Mat& bgr) const {
  const torch::Tensor r = impl_->forward(bgr)[3].squeeze(0).flatten(1).contiguous();
  cv::Mat m(int(r.size(0)), int(r.size(1)), CV_32F);
  std::memcpy(m.data, r.data_ptr<float>(), sizeof(float) * size_t(r.numel()));
  return m;
}

}  // namespace aisketch
