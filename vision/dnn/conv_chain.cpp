// ConvChain on oneDNN: the convolutions are oneDNN's (its JIT kernels for the CPU found at run time, in
// the nChw16c blocked layout, ReLU fused); reflection padding, nearest ×2 up-sampling, 2×2 max pooling
// and the layout changes are done here, in one copy before each convolution ("prepare"), so that an
// up-sampled tensor is never written out at full size and a padded one only once.
//
// Memory: one process-wide arena of three buffers (the prepared input of a convolution and two dense
// tensors, ping-pong), kept between calls and shared by every chain: the encoder and decoder of a
// 768 × 768 portrait need about 115 MB together instead of a buffer per layer. Every forward pass holds
// the arena's lock, so passes of different chains run one at a time (each uses every core).
#include "vision/dnn/conv_chain.hpp"

#include <dnnl.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <new>
#include <stdexcept>

#include "core/input_error.hpp"

namespace aisketch {

namespace {

constexpr int kBlock = 16;  // nChw16c: channels in blocks of 16, the block innermost

enum class OpKind { conv, pool, up };

struct Op {
  OpKind kind = OpKind::conv;
  int in_c = 0, out_c = 0, k = 1;
  bool reflect = false, relu = false;
  std::vector<float> weight, bias;  // O×I×K×K and O
};

// Where a tensor lies: c channels of h × w (the logical size), stored with a halo of `pad` pixels on
// every side, either plain (c planes) or blocked (nChw16c, channels rounded up to 16, the extra ones 0).
struct Layout {
  int c = 0, h = 0, w = 0, pad = 0;
  bool blocked = false;
  int stored_c() const { return blocked ? (c + kBlock - 1) / kBlock * kBlock : c; }
  int sh() const { return h + 2 * pad; }
  int sw() const { return w + 2 * pad; }
  std::size_t floats() const { return std::size_t(stored_c()) * std::size_t(sh()) * std::size_t(sw()); }
  // Offset of channel k at stored row y, stored column x.
  std::size_t at(int k, int y, int x) const {
    if (!blocked) return (std::size_t(k) * std::size_t(sh()) + std::size_t(y)) * std::size_t(sw()) + std::size_t(x);
    return ((std::size_t(k / kBlock) * std::size_t(sh()) + std::size_t(y)) * std::size_t(sw()) + std::size_t(x)) *
               kBlock +
           std::size_t(k % kBlock);
  }
  dnnl::memory::desc desc() const {
    using tag = dnnl::memory::format_tag;
    return dnnl::memory::desc({1, c, sh(), sw()}, dnnl::memory::data_type::f32, blocked ? tag::nChw16c : tag::nchw);
  }
};

int reflect_index(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

// Copies tensor `src` (read ×2 up-sampled by nearest neighbour when `up`) into `dst`'s layout, its halo
// filled by reflection (PyTorch's ReflectionPad2d) and the blocked layout's extra channels zeroed.
void prepare(const float* src, const Layout& s, bool up, float* dst, const Layout& d) {
  const int f = up ? 2 : 1;
  const int rows = (d.blocked ? d.stored_c() / kBlock : d.c) * d.sh();
  const bool fast = s.blocked && d.blocked && s.c % kBlock == 0;  // no extra channels to zero
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& r) {
    for (int row = r.start; row < r.end; ++row) {
      const int y = row % d.sh(), plane = row / d.sh();
      const int sy = reflect_index(y - d.pad, d.h) / f + s.pad;
      if (fast) {  // 16 channels at a time
        const int kb = plane * kBlock;
        float* out = dst + d.at(kb, y, 0);
        for (int x = 0; x < d.sw(); ++x) {
          const int sx = reflect_index(x - d.pad, d.w) / f + s.pad;
          std::memcpy(out + std::size_t(x) * kBlock, src + s.at(kb, sy, sx), sizeof(float) * kBlock);
        }
        continue;
      }
      const int k0 = d.blocked ? plane * kBlock : plane, k1 = d.blocked ? k0 + kBlock : k0 + 1;
      for (int k = k0; k < k1; ++k)
        for (int x = 0; x < d.sw(); ++x) {
          const int sx = reflect_index(x - d.pad, d.w) / f + s.pad;
          dst[d.at(k, y, x)] = k < d.c ? src[s.at(k, sy, sx)] : 0.0f;
        }
    }
  });
}

// 2×2 max pooling, stride 2, rounding down, of a dense blocked tensor into a dense blocked one.
void max_pool(const float* src, const Layout& s, float* dst, const Layout& d) {
  const int rows = d.stored_c() / kBlock * d.h;
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& r) {
    for (int row = r.start; row < r.end; ++row) {
      const int y = row % d.h, kb = row / d.h * kBlock;
      const float* a = src + s.at(kb, 2 * y, 0);
      const float* b = src + s.at(kb, 2 * y + 1, 0);
      float* out = dst + d.at(kb, y, 0);
      for (int x = 0; x < d.w; ++x)
        for (int l = 0; l < kBlock; ++l) {
          const std::size_t i = std::size_t(2 * x) * kBlock + std::size_t(l);
          out[std::size_t(x) * kBlock + std::size_t(l)] =
              std::max(std::max(a[i], a[i + kBlock]), std::max(b[i], b[i + kBlock]));
        }
    }
  });
}

struct AlignedBuffer {
  struct Free {
    void operator()(float* p) const { ::operator delete[](p, std::align_val_t(64)); }
  };
  std::unique_ptr<float[], Free> data;
  std::size_t size = 0;
  float* get(std::size_t n) {
    if (n > size) {
      data.reset(static_cast<float*>(::operator new[](n * sizeof(float), std::align_val_t(64))));
      size = n;
    }
    return data.get();
  }
};

// The buffers every chain's pass uses; its mutex is held for a whole pass.
struct Arena {
  std::mutex mutex;
  AlignedBuffer prepared, dense[2];
};

Arena& arena() {
  static Arena a;
  return a;
}

dnnl::engine& cpu_engine() {
  static dnnl::engine e(dnnl::engine::kind::cpu, 0);
  return e;
}

// What a pass does at one input size: the convolutions' primitives with their weights in the layout
// the primitive chose, and the layout of every tensor along the way.
struct Step {
  OpKind kind = OpKind::conv;
  bool prepare = false, up = false;  // conv: copy the input first (from an up-sampled tensor when `up`)
  Layout src, in, out;               // src: the tensor read; in: a convolution's input (src or its copy)
  int out_buffer = 0;                // the dense buffer written: the source's own once it is copied
  dnnl::convolution_forward primitive;
  dnnl::memory weights, bias;
};

struct Plan {
  std::vector<Step> steps;
  Layout output;
  bool output_up = false;  // the chain ends with an up-sampling, done in the final copy
  std::size_t prepared_floats = 0, dense_floats[2] = {0, 0};
};

}  // namespace

struct ConvChain::Impl {
  std::vector<Op> ops;
  std::mutex mutex;  // the plans
  // By input H, W; a few sizes (a portrait, style sketches). Shared: a pass keeps its plan alive while
  // another thread's new size evicts it from the map.
  std::map<std::pair<int, int>, std::shared_ptr<const Plan>> plans;

  void add(Op op) {
    ops.push_back(std::move(op));
    plans.clear();
  }
  std::shared_ptr<const Plan> plan(int in_c, int h, int w);
};

std::shared_ptr<const Plan> ConvChain::Impl::plan(int in_c, int h, int w) {
  std::lock_guard lock(mutex);
  if (auto it = plans.find({h, w}); it != plans.end()) return it->second;
  if (plans.size() >= 4) plans.erase(plans.begin());
  Plan p;
  Layout cur{in_c, h, w, 0, false};  // the caller's 1×C×H×W blob
  bool up = false;
  int cur_buffer = -1;  // the caller's blob
  // A step's output goes to the dense buffer its source is in when the source was first copied to the
  // prepared buffer, else to the other one.
  auto place = [&](Step& s, bool source_copied) {
    s.out_buffer = source_copied && cur_buffer >= 0 ? cur_buffer : (cur_buffer == 0 ? 1 : 0);
    auto& n = p.dense_floats[s.out_buffer];
    n = std::max(n, s.out.floats());
    cur_buffer = s.out_buffer;
  };
  auto too_small = [&](std::size_t i, const std::string& why) {
    return std::invalid_argument("ConvChain: a " + std::to_string(w) + "×" + std::to_string(h) +
                                 " input is too small for layer " + std::to_string(i + 1) + " (" + why + ")");
  };
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Op& op = ops[i];
    const int lh = cur.h * (up ? 2 : 1), lw = cur.w * (up ? 2 : 1);
    Step s;
    s.kind = op.kind;
    if (op.kind == OpKind::up) {
      if (up) {  // two in a row: the first one is written out
        Layout d{cur.c, lh, lw, 0, true};
        s.kind = OpKind::conv;  // a copy without convolution, marked by an empty primitive
        s.prepare = true, s.up = true, s.src = s.in = cur, s.out = d;
        place(s, false);
        p.steps.push_back(std::move(s));
        cur = d;
      }
      up = true;
      continue;
    }
    if (op.kind == OpKind::pool) {
      if (lh < 2 || lw < 2) throw too_small(i, "2×2 pooling needs 2 pixels");
      if (up || !cur.blocked || cur.pad != 0) {  // only a convolution's dense output is pooled as is
        Layout d{cur.c, lh, lw, 0, true};
        Step c;
        c.kind = OpKind::conv, c.prepare = true, c.up = up, c.src = c.in = cur, c.out = d;
        place(c, false);
        p.steps.push_back(std::move(c));
        cur = d, up = false;
      }
      s.src = s.in = cur;
      s.out = Layout{cur.c, cur.h / 2, cur.w / 2, 0, true};
      place(s, false);
      cur = s.out;
      p.steps.push_back(std::move(s));
      continue;
    }
    const int pad = op.reflect ? op.k / 2 : 0;
    if (pad >= lh || pad >= lw) throw too_small(i, "reflection needs more than " + std::to_string(pad) + " pixels");
    if (lh - op.k + 1 + 2 * pad < 1 || lw - op.k + 1 + 2 * pad < 1) throw too_small(i, "smaller than the kernel");
    // oneDNN's direct kernels take a blocked input, or a plain one for few channels; its padded channels 0
    Layout in{op.in_c, lh, lw, pad, op.in_c >= kBlock};
    s.prepare = up || pad > 0 || cur.blocked != in.blocked || cur.pad != 0 || (in.blocked && in.c % kBlock != 0);
    s.up = up, s.src = cur;
    if (s.prepare) p.prepared_floats = std::max(p.prepared_floats, in.floats());
    s.in = s.prepare ? in : cur;
    s.out = Layout{op.out_c, lh + 2 * pad - op.k + 1, lw + 2 * pad - op.k + 1, 0, true};
    place(s, s.prepare);
    using md = dnnl::memory::desc;
    const md wd({op.out_c, op.in_c, op.k, op.k}, dnnl::memory::data_type::f32, dnnl::memory::format_tag::any);
    const md bd({op.out_c}, dnnl::memory::data_type::f32, dnnl::memory::format_tag::x);
    dnnl::primitive_attr attr;
    if (op.relu) {
      dnnl::post_ops po;
      po.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, 0.0f, 0.0f);
      attr.set_post_ops(po);
    }
    const dnnl::convolution_forward::desc cd(dnnl::prop_kind::forward_inference, dnnl::algorithm::convolution_direct,
                                             s.in.desc(), wd, bd, s.out.desc(), {1, 1}, {0, 0}, {0, 0});
    const dnnl::convolution_forward::primitive_desc pd(cd, attr, cpu_engine());
    s.primitive = dnnl::convolution_forward(pd);
    dnnl::stream stream(cpu_engine());
    const md user({op.out_c, op.in_c, op.k, op.k}, dnnl::memory::data_type::f32, dnnl::memory::format_tag::oihw);
    dnnl::memory given(user, cpu_engine(), const_cast<float*>(op.weight.data()));
    s.weights = dnnl::memory(pd.weights_desc(), cpu_engine());
    dnnl::reorder(given, s.weights).execute(stream, given, s.weights);
    s.bias = dnnl::memory(bd, cpu_engine());
    std::memcpy(s.bias.get_data_handle(), op.bias.data(), sizeof(float) * op.bias.size());
    stream.wait();
    cur = s.out, up = false;
    p.steps.push_back(std::move(s));
  }
  p.output = cur, p.output_up = up;
  auto shared = std::make_shared<const Plan>(std::move(p));
  plans.emplace(std::make_pair(h, w), shared);
  return shared;
}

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
  Op op;
  op.kind = OpKind::conv;
  op.out_c = int(s[0]), op.in_c = int(s[1]), op.k = int(s[2]);
  op.reflect = pad == ChainPad::reflect && op.k > 1, op.relu = relu;
  op.weight = weight.values, op.bias = bias.values;
  impl_->add(std::move(op));
  out_channels_ = int(s[0]);
  ++layers_;
}

void ConvChain::max_pool2() {
  if (layers_ == 0) throw std::logic_error("ConvChain: pooling before the first convolution");
  Op op;
  op.kind = OpKind::pool;
  impl_->add(std::move(op));
  ++layers_;
}

void ConvChain::upsample2() {
  if (layers_ == 0) throw std::logic_error("ConvChain: up-sampling before the first convolution");
  Op op;
  op.kind = OpKind::up;
  impl_->add(std::move(op));
  ++layers_;
}

cv::Mat ConvChain::forward(const cv::Mat& blob) const {
  if (layers_ == 0) throw std::logic_error("ConvChain: no layers");
  if (blob.dims != 4 || blob.size[0] != 1 || blob.size[1] != in_channels_ || blob.type() != CV_32F)
    throw std::invalid_argument("ConvChain: expected a 1×" + std::to_string(in_channels_) + "×H×W float blob");
  const cv::Mat input = blob.isContinuous() ? blob : blob.clone();
  const std::shared_ptr<const Plan> kept = impl_->plan(in_channels_, input.size[2], input.size[3]);
  const Plan& plan = *kept;
  Arena& a = arena();
  std::lock_guard lock(a.mutex);
  float* prepared = a.prepared.get(plan.prepared_floats);
  float* dense[2] = {a.dense[0].get(plan.dense_floats[0]), a.dense[1].get(plan.dense_floats[1])};
  const float* cur = input.ptr<float>();
  try {
    dnnl::stream stream(cpu_engine());
    for (const Step& s : plan.steps) {
      float* out = dense[s.out_buffer];
      if (s.kind == OpKind::pool) {
        max_pool(cur, s.src, out, s.out);
      } else if (!s.primitive) {  // a copy only (an up-sampling or a padded tensor written out dense)
        prepare(cur, s.src, s.up, out, s.out);
      } else {
        const float* in = cur;
        if (s.prepare) {
          prepare(cur, s.src, s.up, prepared, s.in);
          in = prepared;
        }
        dnnl::memory src(s.in.desc(), cpu_engine(), const_cast<float*>(in));
        dnnl::memory dst(s.out.desc(), cpu_engine(), out);
        s.primitive.execute(
            stream, {{DNNL_ARG_SRC, src}, {DNNL_ARG_WEIGHTS, s.weights}, {DNNL_ARG_BIAS, s.bias}, {DNNL_ARG_DST, dst}});
        stream.wait();
      }
      cur = out;
    }
  } catch (const dnnl::error& e) {
    throw std::runtime_error(std::string("ConvChain: oneDNN failed: ") + e.what());
  }
  const Layout& o = plan.output;
  const int f = plan.output_up ? 2 : 1, sizes[4] = {1, o.c, o.h * f, o.w * f};
  cv::Mat result(4, sizes, CV_32F);
  prepare(cur, o, plan.output_up, result.ptr<float>(), Layout{o.c, o.h * f, o.w * f, 0, false});
  return result;
}

}  // namespace aisketch
