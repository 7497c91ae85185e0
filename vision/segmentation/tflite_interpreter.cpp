#include "vision/segmentation/tflite_interpreter.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/input_error.hpp"

namespace aisketch::tflite {

namespace {

std::string shape_text(const std::array<int, 3>& s) {
  return std::to_string(s[0]) + "×" + std::to_string(s[1]) + "×" + std::to_string(s[2]);
}

// A constant as an image: 4-D batch 1, or 1-D (one value per channel).
Blob constant_blob(const Tensor& t) {
  if (t.shape.size() == 1) {
    Blob b(1, 1, t.shape[0]);
    b.v = t.data;
    return b;
  }
  Blob b(t.shape[1], t.shape[2], t.shape[3]);
  b.v = t.data;
  return b;
}

}  // namespace

std::array<int, 3> Interpreter::shape_of(int tensor) const {
  const Tensor& t = model_.tensors[std::size_t(tensor)];
  if (t.shape.size() == 1) return {1, 1, t.shape[0]};
  return {t.shape[1], t.shape[2], t.shape[3]};
}

Interpreter::Interpreter(Model model, const std::string& what) : model_(std::move(model)) {
  const std::size_t n = model_.tensors.size();
  last_use_.assign(n, -1);
  std::vector<bool> known(n, false);  // an activation computed by then, or a constant
  for (std::size_t t = 0; t < n; ++t) known[t] = model_.tensors[t].constant;
  auto image = [&](int t) {
    const Tensor& x = model_.tensors[std::size_t(t)];
    return (x.shape.size() == 4 && x.shape[0] == 1) || (x.constant && x.shape.size() == 1 && !x.data.empty());
  };
  if (!image(model_.input) || model_.tensors[std::size_t(model_.input)].constant)
    throw InputError(what + ": the model's input is not one NHWC image");
  known[std::size_t(model_.input)] = true;
  for (std::size_t i = 0; i < model_.ops.size(); ++i) {
    const Op& op = model_.ops[i];
    const std::string where = what + ": operator " + std::to_string(i) + " (" + op_kind_name(op.kind) + ")";
    auto input = [&](std::size_t k) -> const Tensor& {
      if (k >= op.inputs.size() || op.inputs[k] < 0) throw InputError(where + " lacks an input");
      const int t = op.inputs[k];
      if (!known[std::size_t(t)]) throw InputError(where + " reads a tensor nothing has computed");
      last_use_[std::size_t(t)] = int(i);
      return model_.tensors[std::size_t(t)];
    };
    const Tensor& x = input(0);
    if (!image(op.inputs[0])) throw InputError(where + ": its input is not one NHWC image");
    const std::array<int, 3> s = shape_of(op.inputs[0]);
    std::array<int, 3> out = s;
    auto weights = [&](std::size_t k, int in_c) -> const Tensor& {
      const Tensor& w = input(k);
      if (!w.constant || w.shape.size() != 4 || int(w.data.size()) != w.elements() || (in_c > 0 && w.shape[3] != in_c))
        throw InputError(where + ": its weights do not fit its input");
      return w;
    };
    auto bias = [&](std::size_t k, int channels) {
      if (k >= op.inputs.size() || op.inputs[k] < 0) return;
      const Tensor& b = input(k);
      if (!b.constant || int(b.data.size()) != channels) throw InputError(where + ": its bias does not fit");
    };
    switch (op.kind) {
      case OpKind::Conv2D: {
        const Tensor& w = weights(1, s[2]);
        out = {window_extent(s[0], w.shape[1], op.stride_h, op.padding).out,
               window_extent(s[1], w.shape[2], op.stride_w, op.padding).out, w.shape[0]};
        bias(2, w.shape[0]);
        break;
      }
      case OpKind::DepthwiseConv2D: {
        const Tensor& w = weights(1, -1);
        if (w.shape[0] != 1 || w.shape[3] != s[2] * op.depth_multiplier)
          throw InputError(where + ": its weights do not fit its input");
        out = {window_extent(s[0], w.shape[1], op.stride_h, op.padding).out,
               window_extent(s[1], w.shape[2], op.stride_w, op.padding).out, w.shape[3]};
        bias(2, w.shape[3]);
        break;
      }
      case OpKind::TransposeConvBias: {
        const Tensor& w = weights(1, s[2]);
        out = {transpose_extent(s[0], w.shape[1], op.stride_h, op.padding).out,
               transpose_extent(s[1], w.shape[2], op.stride_w, op.padding).out, w.shape[0]};
        bias(2, w.shape[0]);
        break;
      }
      case OpKind::AveragePool2D:
        out = {window_extent(s[0], op.filter_h, op.stride_h, op.padding).out,
               window_extent(s[1], op.filter_w, op.stride_w, op.padding).out, s[2]};
        break;
      case OpKind::Relu:
      case OpKind::HardSwish:
      case OpKind::Logistic: break;
      case OpKind::Add:
      case OpKind::Mul: {
        input(1);
        if (!image(op.inputs[1])) throw InputError(where + ": its second input is not an image");
        const std::array<int, 3> t = shape_of(op.inputs[1]);
        for (int d = 0; d < 3; ++d) {
          if (s[std::size_t(d)] != t[std::size_t(d)] && s[std::size_t(d)] != 1 && t[std::size_t(d)] != 1)
            throw InputError(where + ": shapes " + shape_text(s) + " and " + shape_text(t) + " do not broadcast");
          out[std::size_t(d)] = std::max(s[std::size_t(d)], t[std::size_t(d)]);
        }
        break;
      }
      case OpKind::ResizeBilinear: {
        const Tensor& size = input(1);
        if (!size.constant || size.ints.size() != 2 || size.ints[0] < 1 || size.ints[1] < 1 || size.ints[0] > 4096 ||
            size.ints[1] > 4096)
          throw InputError(where + ": its output size is not two constant sizes");
        out = {size.ints[0], size.ints[1], s[2]};
        break;
      }
    }
    const int o = op.outputs[0];
    const Tensor& declared = model_.tensors[std::size_t(o)];
    if (declared.constant || !image(o) || shape_of(o) != out)
      throw InputError(where + ": computes " + shape_text(out) + ", where the file declares another shape");
    if (out[0] < 1 || out[1] < 1) throw InputError(where + ": computes an empty image");
    known[std::size_t(o)] = true;
    (void)x;
  }
  if (!known[std::size_t(model_.output)]) throw InputError(what + ": nothing computes the model's output");
}

Blob Interpreter::run(const Blob& input) const {
  const std::array<int, 3> s = input_shape();
  if (input.h != s[0] || input.w != s[1] || input.c != s[2] || input.v.size() != std::size_t(s[0]) * s[1] * s[2])
    throw std::invalid_argument("tflite: the input is " + shape_text({input.h, input.w, input.c}) + ", not " +
                                shape_text(s));
  std::vector<Blob> values(model_.tensors.size());
  values[std::size_t(model_.input)] = input;
  auto blob = [&](int t) -> const Blob& {
    Blob& b = values[std::size_t(t)];
    if (b.v.empty() && model_.tensors[std::size_t(t)].constant) b = constant_blob(model_.tensors[std::size_t(t)]);
    return b;
  };
  auto tensor = [&](const Op& op, std::size_t k) -> const Tensor* {
    return k < op.inputs.size() && op.inputs[k] >= 0 ? &model_.tensors[std::size_t(op.inputs[k])] : nullptr;
  };
  for (std::size_t i = 0; i < model_.ops.size(); ++i) {
    const Op& op = model_.ops[i];
    const Blob& x = blob(op.inputs[0]);
    Blob y;
    switch (op.kind) {
      case OpKind::Conv2D:
        y = conv2d(x, *tensor(op, 1), tensor(op, 2), op.stride_h, op.stride_w, op.padding, op.activation);
        break;
      case OpKind::DepthwiseConv2D:
        y = depthwise_conv2d(x, *tensor(op, 1), tensor(op, 2), op.stride_h, op.stride_w, op.padding,
                             op.depth_multiplier, op.activation);
        break;
      case OpKind::TransposeConvBias:
        y = transpose_conv2d(x, *tensor(op, 1), tensor(op, 2), op.stride_h, op.stride_w, op.padding);
        break;
      case OpKind::AveragePool2D:
        y = average_pool2d(x, op.filter_h, op.filter_w, op.stride_h, op.stride_w, op.padding, op.activation);
        break;
      case OpKind::Relu: y = x, relu(y); break;
      case OpKind::HardSwish: y = x, hard_swish(y); break;
      case OpKind::Logistic: y = x, logistic(y); break;
      case OpKind::Add:
      case OpKind::Mul: y = elementwise(x, blob(op.inputs[1]), op.kind == OpKind::Mul, op.activation); break;
      case OpKind::ResizeBilinear: {
        const Tensor& size = *tensor(op, 1);
        y = resize_bilinear(x, size.ints[0], size.ints[1], op.align_corners, op.half_pixel_centers);
        break;
      }
    }
    values[std::size_t(op.outputs[0])] = std::move(y);
    for (int t : op.inputs)
      if (t >= 0 && t != model_.output && last_use_[std::size_t(t)] == int(i)) values[std::size_t(t)] = Blob();
  }
  return std::move(values[std::size_t(model_.output)]);
}

}  // namespace aisketch::tflite
