#include "vision/segmentation/tflite_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace aisketch::tflite {

namespace {

void rows_in_parallel(int rows, const std::function<void(int)>& row) {
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y) row(y);
  });
}

float bias_of(const Tensor* bias, int k) { return bias && !bias->data.empty() ? bias->data[std::size_t(k)] : 0.0f; }

void check_weights(const Tensor& w, int in_channels, const char* what) {
  if (w.shape.size() != 4 || int(w.data.size()) != w.elements() || w.shape[3] != in_channels)
    throw std::invalid_argument(std::string(what) + ": weights do not match the input's channels");
}

}  // namespace

Extent window_extent(int in, int k, int stride, Padding p) {
  Extent e;
  if (p == Padding::Same) {
    e.out = (in + stride - 1) / stride;
    e.pad_before = std::max((e.out - 1) * stride + k - in, 0) / 2;
  } else {
    e.out = in >= k ? (in - k) / stride + 1 : 0;
  }
  return e;
}

Extent transpose_extent(int in, int k, int stride, Padding p) {
  Extent e;
  if (p == Padding::Same) {
    e.out = in * stride;
    e.pad_before = std::max((in - 1) * stride + k - e.out, 0) / 2;
  } else {
    e.out = (in - 1) * stride + k;
  }
  return e;
}

Blob conv2d(const Blob& in, const Tensor& w, const Tensor* bias, int sh, int sw, Padding p, Activation a) {
  check_weights(w, in.c, "conv2d");
  const int O = w.shape[0], kh = w.shape[1], kw = w.shape[2], C = in.c;
  const Extent ey = window_extent(in.h, kh, sh, p), ex = window_extent(in.w, kw, sw, p);
  Blob out(ey.out, ex.out, O);
  rows_in_parallel(out.h, [&](int y) {
    for (int x = 0; x < out.w; ++x) {
      float* o = &out.at(y, x, 0);
      for (int k = 0; k < O; ++k) o[k] = bias_of(bias, k);
      for (int dy = 0; dy < kh; ++dy) {
        const int iy = y * sh + dy - ey.pad_before;
        if (iy < 0 || iy >= in.h) continue;
        for (int dx = 0; dx < kw; ++dx) {
          const int ix = x * sw + dx - ex.pad_before;
          if (ix < 0 || ix >= in.w) continue;
          const float* src = in.pixel(iy, ix);
          for (int k = 0; k < O; ++k) {
            const float* wk = &w.data[((std::size_t(k) * kh + dy) * kw + dx) * C];
            float s = 0;
            for (int c = 0; c < C; ++c) s += src[c] * wk[c];
            o[k] += s;
          }
        }
      }
    }
  });
  activate(out, a);
  return out;
}

Blob depthwise_conv2d(const Blob& in, const Tensor& w, const Tensor* bias, int sh, int sw, Padding p, int m,
                      Activation a) {
  if (w.shape.size() != 4 || w.shape[0] != 1 || w.shape[3] != in.c * m || int(w.data.size()) != w.elements())
    throw std::invalid_argument("depthwise_conv2d: weights do not match the input's channels");
  const int kh = w.shape[1], kw = w.shape[2], OC = in.c * m;
  const Extent ey = window_extent(in.h, kh, sh, p), ex = window_extent(in.w, kw, sw, p);
  Blob out(ey.out, ex.out, OC);
  rows_in_parallel(out.h, [&](int y) {
    for (int x = 0; x < out.w; ++x) {
      float* o = &out.at(y, x, 0);
      for (int k = 0; k < OC; ++k) o[k] = bias_of(bias, k);
      for (int dy = 0; dy < kh; ++dy) {
        const int iy = y * sh + dy - ey.pad_before;
        if (iy < 0 || iy >= in.h) continue;
        for (int dx = 0; dx < kw; ++dx) {
          const int ix = x * sw + dx - ex.pad_before;
          if (ix < 0 || ix >= in.w) continue;
          const float* src = in.pixel(iy, ix);
          const float* wk = &w.data[(std::size_t(dy) * kw + dx) * OC];
          for (int k = 0; k < OC; ++k) o[k] += src[k / m] * wk[k];
        }
      }
    }
  });
  activate(out, a);
  return out;
}

Blob transpose_conv2d(const Blob& in, const Tensor& w, const Tensor* bias, int sh, int sw, Padding p) {
  check_weights(w, in.c, "transpose_conv2d");
  const int O = w.shape[0], kh = w.shape[1], kw = w.shape[2], C = in.c;
  const Extent ey = transpose_extent(in.h, kh, sh, p), ex = transpose_extent(in.w, kw, sw, p);
  Blob out(ey.out, ex.out, O);
  // Gathered per output pixel (no two rows write the same pixel): each input pixel whose window covers it.
  rows_in_parallel(out.h, [&](int y) {
    for (int x = 0; x < out.w; ++x) {
      float* o = &out.at(y, x, 0);
      for (int k = 0; k < O; ++k) o[k] = bias_of(bias, k);
      for (int dy = 0; dy < kh; ++dy) {
        const int ty = y + ey.pad_before - dy;
        if (ty < 0 || ty % sh != 0 || ty / sh >= in.h) continue;
        for (int dx = 0; dx < kw; ++dx) {
          const int tx = x + ex.pad_before - dx;
          if (tx < 0 || tx % sw != 0 || tx / sw >= in.w) continue;
          const float* src = in.pixel(ty / sh, tx / sw);
          for (int k = 0; k < O; ++k) {
            const float* wk = &w.data[((std::size_t(k) * kh + dy) * kw + dx) * C];
            float s = 0;
            for (int c = 0; c < C; ++c) s += src[c] * wk[c];
            o[k] += s;
          }
        }
      }
    }
  });
  return out;
}

Blob average_pool2d(const Blob& in, int fh, int fw, int sh, int sw, Padding p, Activation a) {
  const Extent ey = window_extent(in.h, fh, sh, p), ex = window_extent(in.w, fw, sw, p);
  Blob out(ey.out, ex.out, in.c);
  for (int y = 0; y < out.h; ++y)
    for (int x = 0; x < out.w; ++x) {
      const int y0 = std::max(y * sh - ey.pad_before, 0), y1 = std::min(y * sh - ey.pad_before + fh, in.h);
      const int x0 = std::max(x * sw - ex.pad_before, 0), x1 = std::min(x * sw - ex.pad_before + fw, in.w);
      const int n = std::max((y1 - y0) * (x1 - x0), 1);
      for (int k = 0; k < in.c; ++k) {
        double s = 0;
        for (int iy = y0; iy < y1; ++iy)
          for (int ix = x0; ix < x1; ++ix) s += in.at(iy, ix, k);
        out.at(y, x, k) = float(s / n);
      }
    }
  activate(out, a);
  return out;
}

Blob resize_bilinear(const Blob& in, int oh, int ow, bool align, bool half) {
  Blob out(oh, ow, in.c);
  auto scale = [&](int i, int o) { return align && o > 1 ? float(i - 1) / float(o - 1) : float(i) / float(o); };
  const float sy = scale(in.h, oh), sx = scale(in.w, ow);
  auto source = [&](int v, float s, int size, int& lo, int& hi) {
    const float f = half ? (float(v) + 0.5f) * s - 0.5f : float(v) * s;
    lo = std::max(int(std::floor(f)), 0);
    hi = std::min(int(std::ceil(f)), size - 1);
    return f;
  };
  for (int y = 0; y < oh; ++y) {
    int y0, y1;
    const float fy = source(y, sy, in.h, y0, y1), wy = fy - float(y0);
    for (int x = 0; x < ow; ++x) {
      int x0, x1;
      const float fx = source(x, sx, in.w, x0, x1), wx = fx - float(x0);
      for (int k = 0; k < in.c; ++k)
        out.at(y, x, k) = in.at(y0, x0, k) * (1 - wy) * (1 - wx) + in.at(y1, x0, k) * wy * (1 - wx) +
                          in.at(y0, x1, k) * (1 - wy) * wx + in.at(y1, x1, k) * wy * wx;
    }
  }
  return out;
}

Blob elementwise(const Blob& a, const Blob& b, bool multiply, Activation act) {
  auto dim = [](int x, int y) {
    if (x != y && x != 1 && y != 1) throw std::invalid_argument("elementwise: shapes that do not broadcast");
    return std::max(x, y);
  };
  Blob out(dim(a.h, b.h), dim(a.w, b.w), dim(a.c, b.c));
  for (int y = 0; y < out.h; ++y)
    for (int x = 0; x < out.w; ++x)
      for (int k = 0; k < out.c; ++k) {
        const float u = a.at(a.h == 1 ? 0 : y, a.w == 1 ? 0 : x, a.c == 1 ? 0 : k),
                    v = b.at(b.h == 1 ? 0 : y, b.w == 1 ? 0 : x, b.c == 1 ? 0 : k);
        out.at(y, x, k) = multiply ? u * v : u + v;
      }
  activate(out, act);
  return out;
}

void relu(Blob& b) {
  for (float& x : b.v) x = std::max(x, 0.0f);
}

void hard_swish(Blob& b) {
  for (float& x : b.v) x = x * std::clamp(x + 3.0f, 0.0f, 6.0f) / 6.0f;
}

void logistic(Blob& b) {
  for (float& x : b.v) x = 1.0f / (1.0f + std::exp(-x));
}

void activate(Blob& b, Activation a) {
  if (a == Activation::Relu) relu(b);
  if (a == Activation::Relu6)
    for (float& x : b.v) x = std::clamp(x, 0.0f, 6.0f);
}

}  // namespace aisketch::tflite
