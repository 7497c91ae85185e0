// A TensorFlow Lite model file read into plain tensors and operators, for the small float networks
// this project runs itself (vision/segmentation/tflite_interpreter.hpp): MediaPipe's selfie
// segmentation. The file is a FlatBuffer (the TFLite schema's Model, version 3); it is read with the
// flatbuffers library's verifier, field by field, so a truncated or corrupt file is refused with a
// message, never read past its end. Constant tensors are dequantized to float32 as they are read
// (float16 weights, and the DEQUANTIZE operators that only carried them are dropped). Only the
// operators the interpreter runs are accepted; any other is refused by name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aisketch::tflite {

enum class OpKind {
  Conv2D,
  DepthwiseConv2D,
  AveragePool2D,
  Relu,
  HardSwish,
  Logistic,
  Add,
  Mul,
  ResizeBilinear,
  TransposeConvBias,  // MediaPipe's custom Convolution2DTransposeBias
};
const char* op_kind_name(OpKind k);

enum class Padding { Same, Valid };
enum class Activation { None, Relu, Relu6 };

struct Tensor {
  std::vector<int> shape;  // NHWC for activations; OHWI for weights
  std::string name;
  bool constant = false;      // holds data from the file
  std::vector<float> data;    // constant float tensors (float16 widened)
  std::vector<int32_t> ints;  // constant int32 tensors (a resize's output size)
  long elements() const;
};

struct Op {
  OpKind kind = OpKind::Relu;
  std::vector<int> inputs, outputs;  // tensor indices; −1 for an absent optional input
  Padding padding = Padding::Same;
  int stride_w = 1, stride_h = 1, filter_w = 1, filter_h = 1, depth_multiplier = 1;
  Activation activation = Activation::None;
  bool align_corners = false, half_pixel_centers = false;
};

struct Model {
  std::vector<Tensor> tensors;
  std::vector<Op> ops;  // in execution order
  int input = -1, output = -1;
};

// Throws std::runtime_error naming `what` (the file, for messages) and the fault: not a TFLite
// FlatBuffer, a field out of bounds, more than one subgraph, input or output, an unsupported operator
// or tensor type, or inconsistent shapes.
Model read_tflite(const std::vector<uint8_t>& bytes, const std::string& what);
Model read_tflite_file(const std::string& path);

}  // namespace aisketch::tflite
