// The AdaIN pieces on tiny tensors: AdaIN gives the style's statistics, each loss is zero where it
// must be and has the value it must have on hand-made cases, and autograd agrees with finite
// differences for every loss.
#include <gtest/gtest.h>

#include <functional>

#include "vision/synthesis/adain.hpp"
#include "vision/synthesis/synthesis_losses.hpp"

namespace aisketch {
namespace {

torch::Tensor rnd(std::vector<int64_t> shape, int seed, double scale = 1.0, double shift = 0.0) {
  torch::manual_seed(uint64_t(seed));
  return torch::randn(shape, torch::kFloat64) * scale + shift;
}

TEST(Adain, OutputHasTheStyleStatisticsForRandomInputs) {
  for (int seed = 0; seed < 20; ++seed) {
    const torch::Tensor content = rnd({2, 5, 7, 6}, seed, 3.0, 1.0), style = rnd({2, 5, 4, 9}, 100 + seed, 0.5, -2.0);
    const Moments s = channel_moments(style);
    const Moments out = channel_moments(adain(content, s));
    EXPECT_TRUE(torch::allclose(out.mean, s.mean, 1e-6, 1e-8)) << seed;
    EXPECT_TRUE(torch::allclose(out.stddev, s.stddev, 1e-3, 1e-4)) << seed;  // eps under the root
  }
}

TEST(Adain, MomentsArePerSampleAndChannel) {
  torch::Tensor x = torch::zeros({2, 3, 4, 4}, torch::kFloat64);
  x[0][1].fill_(5.0);
  x[1][2].copy_(torch::arange(16, torch::kFloat64).view({4, 4}));
  const Moments m = channel_moments(x);
  EXPECT_DOUBLE_EQ(m.mean[0][1].item<double>(), 5.0);
  EXPECT_NEAR(m.stddev[0][1].item<double>(), std::sqrt(kMomentEps), 1e-12);
  EXPECT_DOUBLE_EQ(m.mean[1][2].item<double>(), 7.5);
  EXPECT_NEAR(m.stddev[1][2].item<double>(), std::sqrt(21.25 + kMomentEps), 1e-9);  // biased variance of 0…15
  EXPECT_THROW(channel_moments(torch::zeros({3, 4})), std::invalid_argument);
}

TEST(Adain, AlphaZeroKeepsTheContent) {
  const torch::Tensor c = rnd({1, 3, 5, 5}, 1), s = rnd({1, 3, 5, 5}, 2, 4.0);
  EXPECT_TRUE(torch::allclose(adain(c, channel_moments(s), 0.0), c));
}

TEST(Losses, HandMadeValues) {
  const torch::Tensor a = torch::zeros({1, 2, 2, 2}, torch::kFloat64), b = torch::ones({1, 2, 2, 2}, torch::kFloat64);
  EXPECT_DOUBLE_EQ(content_loss(a, a).item<double>(), 0.0);
  EXPECT_DOUBLE_EQ(content_loss(a, b).item<double>(), 1.0);
  EXPECT_DOUBLE_EQ(self_consistency_loss(b * 0.5, b).item<double>(), 0.25);
  // White output: no ink, no sparsity loss; black output: the mask's mean.
  const torch::Tensor mask = torch::tensor({1.0, 0.0, 1.0, 1.0}, torch::kFloat64).view({1, 1, 2, 2});
  EXPECT_DOUBLE_EQ(sparsity_loss(torch::ones({1, 3, 2, 2}, torch::kFloat64), mask).item<double>(), 0.0);
  EXPECT_DOUBLE_EQ(sparsity_loss(torch::zeros({1, 3, 2, 2}, torch::kFloat64), mask).item<double>(), 0.75);
  EXPECT_THROW(sparsity_loss(torch::zeros({1, 3, 2, 2}), torch::ones({1, 1, 3, 2})), std::invalid_argument);
  // Style: identical features cost nothing; a shift of the means by d costs d² per layer.
  Features f;
  for (int k = 0; k < 4; ++k) f[std::size_t(k)] = rnd({1, 3, 4, 4}, k);
  EXPECT_NEAR(style_loss(f, f).item<double>(), 0.0, 1e-12);
  Features g = f;
  for (auto& t : g) t = t + 0.5;
  EXPECT_NEAR(style_loss(g, f).item<double>(), 4 * 0.25, 1e-9);
}

// Central differences on a few entries against autograd, in double precision.
void expect_gradient_matches(const std::function<torch::Tensor(const torch::Tensor&)>& loss, torch::Tensor x) {
  x = x.clone().set_requires_grad(true);
  loss(x).backward();
  const torch::Tensor grad = x.grad().clone();
  torch::NoGradGuard no_grad;
  const double h = 1e-6;
  const torch::Tensor flat = x.detach().flatten();
  for (int64_t i = 0; i < flat.numel(); i += std::max<int64_t>(1, flat.numel() / 13)) {
    torch::Tensor p = flat.clone(), m = flat.clone();
    p[i] += h, m[i] -= h;
    const double numeric = (loss(p.view(x.sizes())).item<double>() - loss(m.view(x.sizes())).item<double>()) / (2 * h);
    EXPECT_NEAR(grad.flatten()[i].item<double>(), numeric, 1e-5 + 1e-4 * std::abs(numeric)) << "entry " << i;
  }
}

TEST(Losses, GradientsMatchFiniteDifferences) {
  const torch::Tensor target = rnd({2, 3, 4, 4}, 7);
  expect_gradient_matches([&](const torch::Tensor& x) { return content_loss(x, target); }, rnd({2, 3, 4, 4}, 8));
  expect_gradient_matches([&](const torch::Tensor& x) { return self_consistency_loss(x, target); }, rnd({2, 3, 4, 4}, 9));
  const torch::Tensor mask = torch::rand({2, 1, 4, 4}, torch::kFloat64);
  expect_gradient_matches([&](const torch::Tensor& x) { return sparsity_loss(x, mask); }, rnd({2, 3, 4, 4}, 10, 0.3, 0.5));
  Features style;
  for (int k = 0; k < 4; ++k) style[std::size_t(k)] = rnd({2, 3, 5, 5}, 20 + k, 2.0);
  expect_gradient_matches(
      [&](const torch::Tensor& x) {
        Features f = {x, x * 2.0, x.pow(2), x * x.sigmoid()};
        return style_loss(f, style);
      },
      rnd({2, 3, 5, 5}, 11));
  // AdaIN itself, through the content features.
  const Moments s = channel_moments(rnd({1, 3, 4, 4}, 12, 2.0, 1.0));
  expect_gradient_matches([&](const torch::Tensor& x) { return adain(x, s).pow(3).mean(); }, rnd({1, 3, 4, 4}, 13));
}

}  // namespace
}  // namespace aisketch
