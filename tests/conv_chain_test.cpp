// ConvChain (vision/dnn/conv_chain.hpp) against a plain reference written here: convolution with
// reflection or no padding, ReLU, 2×2 max pooling and nearest ×2 up-sampling, on many random shapes;
// shapes that do not chain are refused naming the layer. adain_blob's invariant: each channel leaves
// with the style's mean and (to the variance epsilon) its standard deviation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "core/input_error.hpp"
#include "vision/dnn/conv_chain.hpp"
#include "vision/dnn/dnn_adain_synthesizer.hpp"

namespace aisketch {
namespace {

struct Blob {
  int c = 0, h = 0, w = 0;
  std::vector<float> v;
  float& at(int k, int y, int x) { return v[std::size_t((k * h + y) * w + x)]; }
  float at(int k, int y, int x) const { return v[std::size_t((k * h + y) * w + x)]; }
};

Blob random_blob(std::mt19937& rng, int c, int h, int w) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Blob b{c, h, w, std::vector<float>(std::size_t(c * h * w))};
  for (float& x : b.v) x = u(rng);
  return b;
}

cv::Mat to_mat(const Blob& b) {
  const int sizes[4] = {1, b.c, b.h, b.w};
  return cv::Mat(4, sizes, CV_32F, const_cast<float*>(b.v.data())).clone();
}

Blob from_mat(const cv::Mat& m) {
  Blob b{m.size[1], m.size[2], m.size[3], {}};
  b.v.assign(m.ptr<float>(), m.ptr<float>() + m.total());
  return b;
}

TensorData random_tensor(std::mt19937& rng, std::vector<int64_t> shape) {
  TensorData t{shape, {}};
  std::normal_distribution<float> n(0.0f, 0.3f);
  for (int64_t i = 0; i < t.numel(); ++i) t.values.push_back(n(rng));
  return t;
}

int reflect(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

Blob reference_conv(const Blob& in, const TensorData& wt, const TensorData& bias, bool pad, bool relu) {
  const int o = int(wt.shape[0]), k = int(wt.shape[2]), r = pad ? k / 2 : 0;
  Blob out{o, in.h - (k - 1) + 2 * r, in.w - (k - 1) + 2 * r, {}};
  out.v.assign(std::size_t(out.c * out.h * out.w), 0.0f);
  for (int q = 0; q < o; ++q)
    for (int y = 0; y < out.h; ++y)
      for (int x = 0; x < out.w; ++x) {
        double s = bias.values[std::size_t(q)];
        for (int c = 0; c < in.c; ++c)
          for (int dy = 0; dy < k; ++dy)
            for (int dx = 0; dx < k; ++dx)
              s += double(wt.values[std::size_t(((q * in.c + c) * k + dy) * k + dx)]) *
                   in.at(c, reflect(y + dy - r, in.h), reflect(x + dx - r, in.w));
        out.at(q, y, x) = float(relu ? std::max(0.0, s) : s);
      }
  return out;
}

Blob reference_pool(const Blob& in) {
  Blob out{in.c, in.h / 2, in.w / 2, {}};
  out.v.resize(std::size_t(out.c * out.h * out.w));
  for (int c = 0; c < in.c; ++c)
    for (int y = 0; y < out.h; ++y)
      for (int x = 0; x < out.w; ++x)
        out.at(c, y, x) = std::max(std::max(in.at(c, 2 * y, 2 * x), in.at(c, 2 * y, 2 * x + 1)),
                                   std::max(in.at(c, 2 * y + 1, 2 * x), in.at(c, 2 * y + 1, 2 * x + 1)));
  return out;
}

Blob reference_up(const Blob& in) {
  Blob out{in.c, 2 * in.h, 2 * in.w, {}};
  out.v.resize(std::size_t(out.c * out.h * out.w));
  for (int c = 0; c < in.c; ++c)
    for (int y = 0; y < out.h; ++y)
      for (int x = 0; x < out.w; ++x) out.at(c, y, x) = in.at(c, y / 2, x / 2);
  return out;
}

double max_difference(const Blob& a, const Blob& b) {
  EXPECT_EQ(a.c, b.c);
  EXPECT_EQ(a.h, b.h);
  EXPECT_EQ(a.w, b.w);
  if (a.v.size() != b.v.size()) return 1e9;
  double d = 0;
  for (std::size_t i = 0; i < a.v.size(); ++i) d = std::max(d, double(std::abs(a.v[i] - b.v[i])));
  return d;
}

TEST(ConvChain, ReflectPaddedConvolutionMatchesTheReferenceOnRandomShapes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int cin = 1 + int(rng() % 5), cout = 1 + int(rng() % 6), k = (rng() % 3 == 0) ? 1 : 3;
    const int h = 3 + int(rng() % 14), w = 3 + int(rng() % 14);
    const bool pad = rng() % 4 != 0, relu = rng() % 2 == 0;
    const TensorData wt = random_tensor(rng, {cout, cin, k, k}), b = random_tensor(rng, {cout});
    const Blob in = random_blob(rng, cin, h, w);
    ConvChain chain;
    chain.conv(wt, b, pad ? ChainPad::reflect : ChainPad::none, relu, "layer");
    EXPECT_EQ(chain.in_channels(), cin);
    EXPECT_EQ(chain.out_channels(), cout);
    const Blob got = from_mat(chain.forward(to_mat(in)));
    EXPECT_LT(max_difference(got, reference_conv(in, wt, b, pad, relu)), 1e-4)
        << "trial " << trial << ": " << cin << "→" << cout << " k" << k << " " << h << "×" << w;
  }
}

TEST(ConvChain, PoolingAndUpSamplingMatchTheReferenceInAChain) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int c = 1 + int(rng() % 4), h = 4 + int(rng() % 13), w = 4 + int(rng() % 13);
    const TensorData w1 = random_tensor(rng, {c, c, 3, 3}), b1 = random_tensor(rng, {c});
    const TensorData w2 = random_tensor(rng, {2, c, 3, 3}), b2 = random_tensor(rng, {2});
    const Blob in = random_blob(rng, c, h, w);
    ConvChain chain;
    chain.conv(w1, b1, ChainPad::reflect, true, "a");
    chain.max_pool2();
    chain.upsample2();
    chain.conv(w2, b2, ChainPad::reflect, false, "b");
    EXPECT_EQ(chain.layers(), 4);
    const Blob want =
        reference_conv(reference_up(reference_pool(reference_conv(in, w1, b1, true, true))), w2, b2, true, false);
    EXPECT_LT(max_difference(from_mat(chain.forward(to_mat(in))), want), 1e-4) << "trial " << trial;
  }
}

// Wide layers run in the blocked layout (channels in blocks of 16, the last block part-filled for 20 or
// 24): random chains of up to five layers with pooling, single and double up-sampling, a pooled or
// up-sampled output and 1×1 layers that read a tensor as it is, against the reference.
TEST(ConvChain, RandomWideChainsMatchTheReference) {
  std::mt19937 rng(23);
  const int widths[] = {3, 8, 16, 20, 32};
  for (int trial = 0; trial < 30; ++trial) {
    int c = widths[rng() % 5];
    const int h = 4 + int(rng() % 10), w = 4 + int(rng() % 10);
    Blob want = random_blob(rng, c, h, w);
    const cv::Mat input = to_mat(want);
    ConvChain chain;
    std::string what;
    int pooled = 0;
    for (int layer = 0; layer < 5; ++layer) {
      const int pick = layer == 0 ? 0 : int(rng() % 4);
      if (pick == 1 && pooled < 1 && want.h >= 4 && want.w >= 4) {
        chain.max_pool2();
        want = reference_pool(want);
        ++pooled, what += " pool";
      } else if (pick == 2) {
        chain.upsample2();
        want = reference_up(want);
        what += " up";
      } else {
        const int o = widths[rng() % 5], k = rng() % 3 == 0 ? 1 : 3;
        const bool pad = k == 3 || rng() % 2 == 0, relu = rng() % 2 == 0;
        const TensorData wt = random_tensor(rng, {o, c, k, k}), b = random_tensor(rng, {o});
        chain.conv(wt, b, pad ? ChainPad::reflect : ChainPad::none, relu, "layer");
        want = reference_conv(want, wt, b, pad && k > 1, relu);
        c = o;
        what.append(" ").append(std::to_string(o)).append("k").append(std::to_string(k)).append(pad ? "r" : "");
      }
    }
    EXPECT_LT(max_difference(from_mat(chain.forward(input)), want), 2e-4)
        << "trial " << trial << ": " << input.size[1] << " " << h << "×" << w << what;
    // A second pass (the plan and buffers reused) gives the same numbers.
    EXPECT_LT(max_difference(from_mat(chain.forward(input)), want), 2e-4) << "trial " << trial << " again";
  }
}

// Several threads, each with its own input size (more sizes than the chain keeps plans for), give
// what one thread alone gives: a plan in use survives another size evicting it.
TEST(ConvChain, ThreadsWithManySizesAgreeWithOneThread) {
  std::mt19937 rng(31);
  ConvChain chain;
  chain.conv(random_tensor(rng, {16, 3, 3, 3}), random_tensor(rng, {16}), ChainPad::reflect, true, "a");
  chain.max_pool2();
  chain.conv(random_tensor(rng, {3, 16, 3, 3}), random_tensor(rng, {3}), ChainPad::reflect, false, "b");
  chain.upsample2();
  std::vector<cv::Mat> inputs, alone;
  for (int k = 0; k < 8; ++k) {
    inputs.push_back(to_mat(random_blob(rng, 3, 6 + 2 * k, 8 + k)));
    alone.push_back(chain.forward(inputs.back()));
  }
  std::vector<std::thread> threads;
  std::vector<double> worst(inputs.size(), 0.0);
  for (std::size_t k = 0; k < inputs.size(); ++k)
    threads.emplace_back([&, k] {
      for (int round = 0; round < 20; ++round)
        worst[k] = std::max(worst[k], max_difference(from_mat(chain.forward(inputs[k])), from_mat(alone[k])));
    });
  for (std::thread& t : threads) t.join();
  for (std::size_t k = 0; k < inputs.size(); ++k) EXPECT_EQ(worst[k], 0.0) << "size " << k;
}

TEST(ConvChain, InputsTooSmallForALayerAreRefused) {
  std::mt19937 rng(5);
  ConvChain chain;
  chain.conv(random_tensor(rng, {4, 3, 3, 3}), random_tensor(rng, {4}), ChainPad::reflect, true, "a");
  chain.max_pool2();
  chain.conv(random_tensor(rng, {4, 4, 3, 3}), random_tensor(rng, {4}), ChainPad::reflect, true, "b");
  EXPECT_THROW(chain.forward(to_mat(random_blob(rng, 3, 1, 8))), std::invalid_argument);  // reflection of 1 row
  EXPECT_THROW(chain.forward(to_mat(random_blob(rng, 3, 3, 8))), std::invalid_argument);  // 1 row after pooling
  EXPECT_NO_THROW(chain.forward(to_mat(random_blob(rng, 3, 4, 8))));
}

TEST(ConvChain, ShapesThatDoNotChainAreRefusedNamingTheLayer) {
  std::mt19937 rng(3);
  ConvChain chain;
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              chain.conv(random_tensor(rng, {4, 3, 3}), random_tensor(rng, {4}), ChainPad::reflect, true, "conv11");
            }).find("conv11"),
            std::string::npos);
  EXPECT_NE(message([&] {
              chain.conv(random_tensor(rng, {4, 3, 2, 2}), random_tensor(rng, {4}), ChainPad::none, true, "even");
            }).find("K odd"),
            std::string::npos);
  EXPECT_NE(message([&] {
              chain.conv(random_tensor(rng, {4, 3, 3, 3}), random_tensor(rng, {5}), ChainPad::none, true, "bias");
            }).find("bias"),
            std::string::npos);
  chain.conv(random_tensor(rng, {4, 3, 3, 3}), random_tensor(rng, {4}), ChainPad::reflect, true, "first");
  EXPECT_NE(message([&] {
              chain.conv(random_tensor(rng, {2, 5, 3, 3}), random_tensor(rng, {2}), ChainPad::reflect, true, "conv21");
            }).find("takes 5 channels, the layer before gives 4"),
            std::string::npos);
  EXPECT_THROW(chain.forward(to_mat(random_blob(rng, 2, 8, 8))), std::invalid_argument);
  EXPECT_THROW(ConvChain().forward(to_mat(random_blob(rng, 3, 8, 8))), std::logic_error);
  EXPECT_THROW(ConvChain().max_pool2(), std::logic_error);
}

TEST(AdainBlob, EveryChannelLeavesWithTheStylesMoments) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int c = 1 + int(rng() % 8), h = 2 + int(rng() % 20), w = 2 + int(rng() % 20);
    Blob in = random_blob(rng, c, h, w);
    for (float& x : in.v) x = 3.0f * x + 2.0f;
    std::vector<float> mean, sd;
    std::uniform_real_distribution<float> u(0.1f, 4.0f);
    for (int k = 0; k < c; ++k) mean.push_back(u(rng) - 2.0f), sd.push_back(u(rng));
    const Blob out = from_mat(adain_blob(to_mat(in), mean, sd));
    for (int k = 0; k < c; ++k) {
      double s = 0, s2 = 0, si = 0, si2 = 0;
      const int n = h * w;
      for (int i = 0; i < n; ++i) {
        const double x = out.v[std::size_t(k * n + i)], y = in.v[std::size_t(k * n + i)];
        s += x, s2 += x * x, si += y, si2 += y * y;
      }
      const double m = s / n, var = s2 / n - m * m, var_in = si2 / n - (si / n) * (si / n);
      EXPECT_NEAR(m, mean[std::size_t(k)], 1e-4);
      // σ_out = σ_s · σ_in / sqrt(σ_in² + ε)
      EXPECT_NEAR(std::sqrt(std::max(0.0, var)), sd[std::size_t(k)] * std::sqrt(var_in / (var_in + 1e-5)), 1e-3);
    }
  }
  EXPECT_THROW(adain_blob(to_mat(random_blob(rng, 3, 4, 4)), {0, 0}, {1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace aisketch
