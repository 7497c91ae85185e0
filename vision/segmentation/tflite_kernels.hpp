// The float kernels of the TFLite operators the interpreter runs (vision/segmentation/tflite_interpreter.hpp),
// on one image at a time in NHWC order, with TFLite's own conventions: SAME padding puts the odd pixel
// after, an average pool averages the pixels inside the image only, a bilinear resize with
// half-pixel centres samples at (y + ½)·scale − ½ clamped to the image, weights are OHWI (a depthwise
// kernel 1 × kh × kw × channels·multiplier). Rows run in parallel (cv::parallel_for_).
#pragma once

#include <vector>

#include "vision/segmentation/tflite_model.hpp"

namespace aisketch::tflite {

struct Blob {
  int h = 0, w = 0, c = 0;
  std::vector<float> v;  // (y·w + x)·c + k
  Blob() = default;
  Blob(int h_, int w_, int c_) : h(h_), w(w_), c(c_), v(std::size_t(h_) * std::size_t(w_) * std::size_t(c_), 0.0f) {}
  float& at(int y, int x, int k) {
    return v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(c) + std::size_t(k)];
  }
  float at(int y, int x, int k) const {
    return v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(c) + std::size_t(k)];
  }
  const float* pixel(int y, int x) const {
    return &v[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(c)];
  }
};

// The output size and the padding before, along one axis, for a window of `k` at `stride`.
struct Extent {
  int out = 0, pad_before = 0;
};
Extent window_extent(int in, int k, int stride, Padding p);
Extent transpose_extent(int in, int k, int stride, Padding p);

// weights OHWI; bias: one per output channel, or empty.
Blob conv2d(const Blob& in, const Tensor& weights, const Tensor* bias, int stride_h, int stride_w, Padding p,
            Activation a);
Blob depthwise_conv2d(const Blob& in, const Tensor& weights, const Tensor* bias, int stride_h, int stride_w, Padding p,
                      int multiplier, Activation a);
Blob transpose_conv2d(const Blob& in, const Tensor& weights, const Tensor* bias, int stride_h, int stride_w, Padding p);
Blob average_pool2d(const Blob& in, int filter_h, int filter_w, int stride_h, int stride_w, Padding p, Activation a);
Blob resize_bilinear(const Blob& in, int out_h, int out_w, bool align_corners, bool half_pixel_centers);
// a ∘ b with numpy broadcasting over each axis of size 1 (add or multiply).
Blob elementwise(const Blob& a, const Blob& b, bool multiply, Activation act);

void relu(Blob& b);
void hard_swish(Blob& b);  // x · relu6(x + 3) / 6
void logistic(Blob& b);
void activate(Blob& b, Activation a);

}  // namespace aisketch::tflite
