// A chain of convolution layers run on oneDNN (Intel's deep-learning primitives, a Debian package),
// without libtorch: 1×1 and K×K convolutions (stride 1) with reflection or no padding, ReLU, 2×2 max
// pooling and nearest ×2 up-sampling — every layer the AdaIN encoder and decoder use, in the order they
// are added. Weights come from safetensors (PyTorch's O×I×K×K layout); blobs are 1×C×H×W float (NCHW).
//
// Why: libtorch's start alone costs a cold `draw` about 0.4 s of CPU, more than the network's forward
// pass; oneDNN starts in milliseconds and its JIT kernels for the CPU found at run time (AVX2, AVX-512)
// ran the portrait network's convolutions 2–4× faster than OpenCV 4.6's dnn module.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "vision/safetensors_reader.hpp"

namespace aisketch {

enum class ChainPad { none, reflect };  // reflect: PyTorch's ReflectionPad2d((K-1)/2), edge not repeated

class ConvChain {
 public:
  ConvChain();
  ~ConvChain();
  ConvChain(ConvChain&&) noexcept;
  ConvChain& operator=(ConvChain&&) noexcept;

  // weight O×I×K×K (K odd), bias O; the first layer fixes the input's channels, each next one must take
  // the channels the chain gives. Throws InputError naming `what` when a shape does not fit.
  void conv(const TensorData& weight, const TensorData& bias, ChainPad pad, bool relu, const std::string& what);
  void max_pool2();  // 2×2, stride 2 (H and W halve, rounding down)
  void upsample2();  // nearest neighbour, ×2 in H and W
  int in_channels() const { return in_channels_; }
  int out_channels() const { return out_channels_; }
  int layers() const { return layers_; }

  // 1×in_channels×H×W CV_32F in; 1×out_channels×H'×W' out. Safe from several threads (one at a time).
  cv::Mat forward(const cv::Mat& blob) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int in_channels_ = 0, out_channels_ = 0, layers_ = 0;
};

}  // namespace aisketch
