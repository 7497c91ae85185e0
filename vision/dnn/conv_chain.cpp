#include "vision/dnn/conv_chain.hpp"

#include <mutex>
#include <stdexcept>

#include <opencv2/dnn.hpp>

#include "core/input_error.hpp"

namespace aisketch {

struct ConvChain::Impl {
  cv::dnn::Net net;
  std::mutex mutex;  // a Net keeps its buffers between calls
  void add(const std::string& type, cv::dnn::LayerParams p, int index) {
    p.type = type;
    p.name = type + "_" + std::to_string(index);
    net.addLayerToPrev(p.name, type, p);
  }
};

ConvChain::ConvChain() : impl_(std::make_unique<Impl>()) {}
ConvChain::~ConvChain() = default;
ConvChain::ConvChain(ConvChain&&) noexcept = default;
ConvChain& ConvChain::operator=(ConvChain&&) noexcept = default;

void ConvChain::conv(const TensorData& weight, const TensorData& bias, ChainPad pad, bool relu,
                     const std::string& what) {
  const auto& s = weight.shape;
  if (s.size() != 4 || s[2] != s[3] || s[2] % 2 == 0 || s[0] < 1 || s[1] < 1)
    throw InputError(what + ": a convolution kernel must be O×I×K×K with K odd");
  if (bias.shape.size() != 1 || bias.shape[0] != s[0])
    throw InputError(what + ": the bias must have one value per output channel (" + std::to_string(s[0]) + ")");
  if (layers_ > 0 && s[1] != out_channels_)
    throw InputError(what + ": takes " + std::to_string(s[1]) + " channels, the layer before gives " +
                     std::to_string(out_channels_));
  if (layers_ == 0) in_channels_ = int(s[1]);
  const int k = int(s[2]);
  if (pad == ChainPad::reflect && k > 1) {
    cv::dnn::LayerParams p;
    const int h = k / 2, paddings[8] = {0, 0, 0, 0, h, h, h, h};  // before/after for N, C, H, W
    p.set("paddings", cv::dnn::DictValue::arrayInt(paddings, 8));
    p.set("type", "reflect");
    impl_->add("Padding", p, layers_);
  }
  cv::dnn::LayerParams p;
  const int sizes[4] = {int(s[0]), int(s[1]), k, k};
  p.blobs = {cv::Mat(4, sizes, CV_32F, const_cast<float*>(weight.values.data())).clone(),
             cv::Mat(1, sizes[0], CV_32F, const_cast<float*>(bias.values.data())).clone()};
  p.set("kernel_size", k);
  p.set("num_output", sizes[0]);
  p.set("bias_term", true);
  impl_->add("Convolution", p, layers_);
  if (relu) impl_->add("ReLU", cv::dnn::LayerParams(), layers_);
  out_channels_ = sizes[0];
  ++layers_;
}

void ConvChain::max_pool2() {
  if (layers_ == 0) throw std::logic_error("ConvChain: pooling before the first convolution");
  cv::dnn::LayerParams p;
  p.set("pool", "max");
  p.set("kernel_size", 2);
  p.set("stride", 2);
  p.set("ceil_mode", false);  // PyTorch rounds odd sizes down; Caffe, the layer's default, up
  impl_->add("Pooling", p, layers_++);
}

void ConvChain::upsample2() {
  if (layers_ == 0) throw std::logic_error("ConvChain: up-sampling before the first convolution");
  cv::dnn::LayerParams p;
  p.set("interpolation", "nearest");
  p.set("zoom_factor", 2);
  impl_->add("Resize", p, layers_++);
}

cv::Mat ConvChain::forward(const cv::Mat& blob) const {
  if (layers_ == 0) throw std::logic_error("ConvChain: no layers");
  if (blob.dims != 4 || blob.size[0] != 1 || blob.size[1] != in_channels_ || blob.type() != CV_32F)
    throw std::invalid_argument("ConvChain: expected a 1×" + std::to_string(in_channels_) + "×H×W float blob");
  std::lock_guard lock(impl_->mutex);
  impl_->net.setInput(blob);
  return impl_->net.forward().clone();
}

}  // namespace aisketch
