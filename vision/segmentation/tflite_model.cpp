#include "vision/segmentation/tflite_model.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include <flatbuffers/flatbuffers.h>

#include "core/input_error.hpp"

namespace aisketch::tflite {

namespace {

// The TFLite schema's field numbers (schema.fbs, version 3) that this reader uses.
namespace field {
constexpr int kModelOperatorCodes = 1, kModelSubgraphs = 2, kModelBuffers = 4;
constexpr int kCodeDeprecatedBuiltin = 0, kCodeCustom = 1, kCodeBuiltin = 3;
constexpr int kGraphTensors = 0, kGraphInputs = 1, kGraphOutputs = 2, kGraphOperators = 3;
constexpr int kTensorShape = 0, kTensorType = 1, kTensorBuffer = 2, kTensorName = 3;
constexpr int kBufferData = 0;
constexpr int kOpCodeIndex = 0, kOpInputs = 1, kOpOutputs = 2, kOpOptions = 4, kOpCustomOptions = 5;
}  // namespace field

// BuiltinOperator values.
constexpr int kAdd = 0, kAveragePool = 1, kConv = 3, kDepthwise = 4, kDequantize = 6, kLogistic = 14, kMul = 18,
              kRelu = 19, kResizeBilinear = 23, kCustom = 32, kHardSwish = 117;
// TensorType values.
constexpr int kFloat32 = 0, kFloat16 = 1, kInt32 = 2;

flatbuffers::voffset_t vt(int f) { return flatbuffers::voffset_t(4 + 2 * f); }

// One table of the file, every access checked by the verifier first.
class Node {
 public:
  Node(const flatbuffers::Table* t, flatbuffers::Verifier* v, const std::string* what) : t_(t), v_(v), what_(what) {}

  template <class T>
  T scalar(int f, T fallback) const {
    if (!t_->VerifyField<T>(*v_, vt(f), sizeof(T))) fail("a field out of bounds");
    return t_->GetField<T>(vt(f), fallback);
  }
  std::optional<Node> table(int f) const {
    if (!t_->VerifyOffset(*v_, vt(f))) fail("a table offset out of bounds");
    const auto* p = t_->GetPointer<const flatbuffers::Table*>(vt(f));
    if (!p) return std::nullopt;
    return start(p);
  }
  std::vector<Node> tables(int f) const {
    const auto* vec = vector<flatbuffers::Offset<flatbuffers::Table>>(f);
    std::vector<Node> out;
    if (!vec) return out;
    for (flatbuffers::uoffset_t i = 0; i < vec->size(); ++i) out.push_back(start(vec->Get(i)));
    return out;
  }
  template <class T>
  const flatbuffers::Vector<T>* vector(int f) const {
    if (!t_->VerifyOffset(*v_, vt(f))) fail("a vector offset out of bounds");
    const auto* vec = t_->GetPointer<const flatbuffers::Vector<T>*>(vt(f));
    if (vec && !v_->VerifyVector(vec)) fail("a vector out of bounds");
    return vec;
  }
  std::vector<int> ints(int f) const {
    const auto* vec = vector<int32_t>(f);
    return vec ? std::vector<int>(vec->begin(), vec->end()) : std::vector<int>{};
  }
  std::string string(int f) const {
    if (!t_->VerifyOffset(*v_, vt(f))) fail("a string offset out of bounds");
    const auto* s = t_->GetPointer<const flatbuffers::String*>(vt(f));
    if (s && !v_->VerifyString(s)) fail("a string out of bounds");
    return s ? s->str() : std::string();
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(*what_ + ": not a valid TFLite model (" + why + ")");
  }
  static Node root(const flatbuffers::Table* t, flatbuffers::Verifier* v, const std::string* what) {
    return Node(t, v, what).start(t);
  }

 private:
  Node start(const flatbuffers::Table* p) const {
    if (!p->VerifyTableStart(*v_)) fail("a table out of bounds");
    v_->EndTable();  // fields are verified as they are read, not now
    return Node(p, v_, what_);
  }
  const flatbuffers::Table* t_;
  flatbuffers::Verifier* v_;
  const std::string* what_;
};

float half_to_float(uint16_t h) {
  const int sign = h >> 15, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
  float v;
  if (exponent == 0)
    v = std::ldexp(float(mantissa), -24);
  else if (exponent == 31)
    v = mantissa ? NAN : INFINITY;
  else
    v = std::ldexp(float(mantissa | 0x400), exponent - 25);
  return sign ? -v : v;
}

Activation activation_of(int8_t code, const Node& n) {
  switch (code) {
    case 0: return Activation::None;
    case 1: return Activation::Relu;
    case 3: return Activation::Relu6;
    default: n.fail("fused activation " + std::to_string(int(code)) + " is not supported");
  }
}

Padding padding_of(int8_t code, const Node& n) {
  if (code == 0) return Padding::Same;
  if (code == 1) return Padding::Valid;
  n.fail("padding " + std::to_string(int(code)) + " is not supported");
}

// The operator's kind and options from its code and its builtin or custom options.
Op read_op(const Node& op, int code, const std::string& custom) {
  Op o;
  o.inputs = op.ints(field::kOpInputs);
  o.outputs = op.ints(field::kOpOutputs);
  const std::optional<Node> opt = op.table(field::kOpOptions);
  auto need = [&]() -> const Node& {
    if (!opt) op.fail("operator options missing");
    return *opt;
  };
  switch (code) {
    case kConv: {
      o.kind = OpKind::Conv2D;
      const Node& n = need();
      o.padding = padding_of(n.scalar<int8_t>(0, 0), n);
      o.stride_w = n.scalar<int32_t>(1, 1), o.stride_h = n.scalar<int32_t>(2, 1);
      o.activation = activation_of(n.scalar<int8_t>(3, 0), n);
      if (n.scalar<int32_t>(4, 1) != 1 || n.scalar<int32_t>(5, 1) != 1) n.fail("dilated convolution");
      break;
    }
    case kDepthwise: {
      o.kind = OpKind::DepthwiseConv2D;
      const Node& n = need();
      o.padding = padding_of(n.scalar<int8_t>(0, 0), n);
      o.stride_w = n.scalar<int32_t>(1, 1), o.stride_h = n.scalar<int32_t>(2, 1);
      o.depth_multiplier = n.scalar<int32_t>(3, 1);
      o.activation = activation_of(n.scalar<int8_t>(4, 0), n);
      if (n.scalar<int32_t>(5, 1) != 1 || n.scalar<int32_t>(6, 1) != 1) n.fail("dilated convolution");
      break;
    }
    case kAveragePool: {
      o.kind = OpKind::AveragePool2D;
      const Node& n = need();
      o.padding = padding_of(n.scalar<int8_t>(0, 0), n);
      o.stride_w = n.scalar<int32_t>(1, 1), o.stride_h = n.scalar<int32_t>(2, 1);
      o.filter_w = n.scalar<int32_t>(3, 1), o.filter_h = n.scalar<int32_t>(4, 1);
      o.activation = activation_of(n.scalar<int8_t>(5, 0), n);
      break;
    }
    case kAdd:
    case kMul:
      o.kind = code == kAdd ? OpKind::Add : OpKind::Mul;
      if (opt) o.activation = activation_of(opt->scalar<int8_t>(0, 0), *opt);
      break;
    case kResizeBilinear:
      o.kind = OpKind::ResizeBilinear;
      if (opt)
        o.align_corners = opt->scalar<uint8_t>(2, 0) != 0, o.half_pixel_centers = opt->scalar<uint8_t>(3, 0) != 0;
      break;
    case kRelu: o.kind = OpKind::Relu; break;
    case kHardSwish: o.kind = OpKind::HardSwish; break;
    case kLogistic: o.kind = OpKind::Logistic; break;
    case kCustom: {
      if (custom != "Convolution2DTransposeBias") op.fail("custom operator '" + custom + "' is not supported");
      o.kind = OpKind::TransposeConvBias;
      // Its options are the raw TfLiteTransposeConvParams: padding (1 same, 2 valid), stride w, h.
      const auto* raw = op.vector<uint8_t>(field::kOpCustomOptions);
      if (!raw || raw->size() < 12) op.fail("Convolution2DTransposeBias without its options");
      int32_t p[3];
      std::memcpy(p, raw->data(), sizeof p);
      if (p[0] != 1 && p[0] != 2) op.fail("Convolution2DTransposeBias padding " + std::to_string(p[0]));
      o.padding = p[0] == 1 ? Padding::Same : Padding::Valid;
      o.stride_w = p[1], o.stride_h = p[2];
      break;
    }
    default: op.fail("operator " + std::to_string(code) + " is not supported");
  }
  if (o.stride_w < 1 || o.stride_h < 1 || o.stride_w > 4096 || o.stride_h > 4096 || o.filter_w < 1 || o.filter_h < 1 ||
      o.filter_w > 4096 || o.filter_h > 4096 || o.depth_multiplier < 1)
    op.fail(std::string(op_kind_name(o.kind)) + " with a stride, filter or multiplier out of range");
  return o;
}

Tensor read_tensor(const Node& t, const std::vector<Node>& buffers) {
  Tensor out;
  out.shape = t.ints(field::kTensorShape);
  out.name = t.string(field::kTensorName);
  for (int d : out.shape)
    if (d < 1 || d > (1 << 16)) t.fail("tensor '" + out.name + "' has a dimension out of range");
  if (out.shape.size() > 4) t.fail("tensor '" + out.name + "' has more than four dimensions");
  const int type = t.scalar<int8_t>(field::kTensorType, 0);
  const uint32_t b = t.scalar<uint32_t>(field::kTensorBuffer, 0);
  if (b >= buffers.size()) t.fail("tensor '" + out.name + "' names a buffer past the end");
  const auto* data = buffers[b].vector<uint8_t>(field::kBufferData);
  if (!data || data->size() == 0) {
    if (type != kFloat32) t.fail("tensor '" + out.name + "' is neither float32 nor constant");
    return out;
  }
  const long n = out.elements();
  const std::size_t width = type == kFloat32 || type == kInt32 ? 4 : type == kFloat16 ? 2 : 0;
  if (width == 0) t.fail("tensor '" + out.name + "' has type " + std::to_string(type) + ", which is not supported");
  if (std::size_t(n) * width != data->size()) t.fail("tensor '" + out.name + "' holds the wrong number of bytes");
  out.constant = true;
  const uint8_t* p = data->data();
  if (type == kInt32) {
    out.ints.resize(std::size_t(n));
    std::memcpy(out.ints.data(), p, data->size());
  } else if (type == kFloat32) {
    out.data.resize(std::size_t(n));
    std::memcpy(out.data.data(), p, data->size());
  } else {
    out.data.resize(std::size_t(n));
    for (long i = 0; i < n; ++i) {
      uint16_t h;
      std::memcpy(&h, p + 2 * i, 2);
      out.data[std::size_t(i)] = half_to_float(h);
    }
  }
  return out;
}

}  // namespace

const char* op_kind_name(OpKind k) {
  static const char* names[] = {
      "conv2d", "depthwise_conv2d", "average_pool2d",     "relu", "hard_swish", "logistic", "add",
      "mul",    "resize_bilinear",  "transpose_conv_bias"};
  return names[int(k)];
}

long Tensor::elements() const {
  long n = 1;
  for (int d : shape) n *= d;
  return n;
}

Model read_tflite(const std::vector<uint8_t>& bytes, const std::string& what) {
  if (bytes.size() < 8 || !flatbuffers::BufferHasIdentifier(bytes.data(), "TFL3"))
    throw InputError(what + ": not a TFLite model (no TFL3 identifier)");
  flatbuffers::Verifier verifier(bytes.data(), bytes.size());
  if (!verifier.VerifyOffset(0))
    throw InputError(what + ": not a valid TFLite model (its root table is out of bounds)");
  const Node root = Node::root(flatbuffers::GetRoot<flatbuffers::Table>(bytes.data()), &verifier, &what);
  std::vector<std::pair<int, std::string>> codes;
  for (const Node& c : root.tables(field::kModelOperatorCodes)) {
    const int code =
        std::max<int>(c.scalar<int8_t>(field::kCodeDeprecatedBuiltin, 0), c.scalar<int32_t>(field::kCodeBuiltin, 0));
    codes.emplace_back(code, c.string(field::kCodeCustom));
  }
  const std::vector<Node> buffers = root.tables(field::kModelBuffers), graphs = root.tables(field::kModelSubgraphs);
  if (graphs.size() != 1) root.fail(std::to_string(graphs.size()) + " subgraphs, not one");
  const Node& g = graphs.front();
  Model m;
  for (const Node& t : g.tables(field::kGraphTensors)) m.tensors.push_back(read_tensor(t, buffers));
  const std::vector<int> ins = g.ints(field::kGraphInputs), outs = g.ints(field::kGraphOutputs);
  if (ins.size() != 1 || outs.size() != 1) g.fail("not one input and one output");
  m.input = ins[0], m.output = outs[0];
  const int n_tensors = int(m.tensors.size());
  auto valid = [&](int t) { return t >= 0 && t < n_tensors; };
  if (!valid(m.input) || !valid(m.output)) g.fail("the input or output names no tensor");
  for (const Node& op : g.tables(field::kGraphOperators)) {
    const uint32_t idx = op.scalar<uint32_t>(field::kOpCodeIndex, 0);
    if (idx >= codes.size()) op.fail("an operator code past the end");
    const auto& [code, custom] = codes[idx];
    if (code == kDequantize) {
      // A float16 constant widened once here; the operator only carried it.
      const std::vector<int> in = op.ints(field::kOpInputs), out = op.ints(field::kOpOutputs);
      if (in.size() != 1 || out.size() != 1 || !valid(in[0]) || !valid(out[0]) ||
          !m.tensors[std::size_t(in[0])].constant)
        op.fail("a DEQUANTIZE of anything but a constant");
      Tensor& dst = m.tensors[std::size_t(out[0])];
      const Tensor& src = m.tensors[std::size_t(in[0])];
      if (dst.shape != src.shape) op.fail("a DEQUANTIZE that changes the shape");
      dst.data = src.data, dst.constant = true;
      continue;
    }
    Op o = read_op(op, code, custom);
    for (int t : o.inputs)
      if (t != -1 && !valid(t)) op.fail("an operator input names no tensor");
    if (o.outputs.size() != 1 || !valid(o.outputs[0])) op.fail("an operator without its one output");
    m.ops.push_back(std::move(o));
  }
  if (m.ops.empty()) root.fail("no operators");
  return m;
}

Model read_tflite_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  constexpr std::streamoff kMaxBytes = 64 << 20;
  if (size < 0 || size > kMaxBytes) throw InputError(path + ": not a model this project runs (over 64 MB)");
  in.seekg(0);
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!in) throw InputError(path + ": cannot be read");
  return read_tflite(bytes, path);
}

}  // namespace aisketch::tflite
