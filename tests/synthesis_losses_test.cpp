// The AdaIN pieces on tiny tensors: AdaIN gives the style's statistics, each loss is zero where it
// must be and has the value it must have on hand-made cases, and autograd agrees with finite
// differences for every loss.
#include <gtest/gtest.h>

#include <algorithm>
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

// A vertical artist's line at column `col` of an n×n image, its far map for `tol` (0 within 1 px,
// rising by 1/tol a pixel beyond), and an output (3 channels, 1 = paper) with ink on the columns given.
struct PairedCase {
  torch::Tensor target, far;
  static PairedCase line(int n, int col, int tol) {
    PairedCase c{torch::zeros({1, 1, n, n}, torch::kFloat64), torch::zeros({1, 1, n, n}, torch::kFloat64)};
    for (int x = 0; x < n; ++x) {
      c.target.index_put_({0, 0, torch::indexing::Slice(), x}, x == col ? 1.0 : 0.0);
      c.far.index_put_({0, 0, torch::indexing::Slice(), x}, std::clamp((std::abs(x - col) - 1.0) / tol, 0.0, 1.0));
    }
    return c;
  }
};

torch::Tensor output_with_ink(int n, const std::vector<int>& cols) {
  torch::Tensor o = torch::ones({1, 3, n, n}, torch::kFloat64);
  for (int x : cols) o.index_put_({0, torch::indexing::Slice(), torch::indexing::Slice(), x}, 0.0);
  return o;
}

TEST(Losses, PairedLossForgivesSmallShiftsAndCountsStrayAndMissedInk) {
  const int n = 16, tol = 3;
  const PairedCase c = PairedCase::line(n, 8, tol);
  const double artist = n + kPairedInkFloor * n * n;  // the artist's ink in pixels, + the floor
  EXPECT_NEAR(paired_loss(output_with_ink(n, {8}), c.target, c.far, tol).item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(paired_loss(output_with_ink(n, {9}), c.target, c.far, tol).item<double>(), 0.0, 1e-12)
      << "1 px off is on the line";
  EXPECT_NEAR(paired_loss(output_with_ink(n, {10}), c.target, c.far, tol).item<double>(), (n / 3.0) / artist, 1e-12)
      << "2 px off: a third of far";
  EXPECT_NEAR(paired_loss(output_with_ink(n, {}), c.target, c.far, tol).item<double>(), n / artist, 1e-12)
      << "nothing drawn: all missed";
  // A line further away than the tolerance misses the artist's and strays fully.
  EXPECT_NEAR(paired_loss(output_with_ink(n, {14}), c.target, c.far, tol).item<double>(), 2 * n / artist, 1e-12);
  EXPECT_THROW(paired_loss(output_with_ink(n, {}), c.target, c.far.slice(2, 0, 4), tol), std::invalid_argument);
  // The missed weight scales the missed share only: stray ink costs the same, missed lines more.
  EXPECT_NEAR(paired_loss(output_with_ink(n, {}), c.target, c.far, tol, 2.5).item<double>(), 2.5 * n / artist, 1e-12);
  EXPECT_NEAR(paired_loss(output_with_ink(n, {8, 14}), c.target, c.far, tol, 2.5).item<double>(), n / artist, 1e-12)
      << "stray only";
  EXPECT_NEAR(paired_loss(output_with_ink(n, {14}), c.target, c.far, tol, 0.0).item<double>(), n / artist, 1e-12)
      << "missed ignored";
  EXPECT_THROW(paired_loss(output_with_ink(n, {}), c.target, c.far, tol, -1.0), std::invalid_argument);
}

TEST(Losses, PairedLossRisesWithStrayInkOnRandomSketches) {
  for (int seed = 0; seed < 20; ++seed) {
    torch::manual_seed(uint64_t(seed));
    const int n = 12, tol = int(seed % 3) + 1;
    const torch::Tensor target = (torch::rand({2, 1, n, n}, torch::kFloat64) < 0.1).to(torch::kFloat64);
    const torch::Tensor far = torch::rand({2, 1, n, n}, torch::kFloat64) * (1.0 - target);
    const torch::Tensor out = torch::rand({2, 3, n, n}, torch::kFloat64);
    const double base = paired_loss(out, target, far, tol).item<double>();
    EXPECT_GE(base, 0.0) << seed;
    // Counting ink as further from the artist's lines never lowers the loss.
    EXPECT_GE(paired_loss(out, target, (far + 0.3).clamp(0.0, 1.0), tol).item<double>(), base - 1e-12) << seed;
    // Nothing drawn misses all of the artist's ink; the artist's own picture scores 0.
    const torch::Tensor ink = target.sum({1, 2, 3});
    EXPECT_NEAR(paired_loss(torch::ones({2, 3, n, n}, torch::kFloat64), target, far, tol).item<double>(),
                (ink / (ink + kPairedInkFloor * n * n)).mean().item<double>(), 1e-12);
    // Stray ink on blank paper is bounded by the floor: a black crop costs at most 1 / floor.
    EXPECT_LE(paired_loss(torch::zeros({2, 3, n, n}, torch::kFloat64), torch::zeros({2, 1, n, n}, torch::kFloat64),
                          torch::ones({2, 1, n, n}, torch::kFloat64), tol)
                  .item<double>(),
              1.0 / kPairedInkFloor + 1e-9);
    EXPECT_NEAR(paired_loss((1.0 - target).expand({2, 3, n, n}), target, far, tol).item<double>(), 0.0, 1e-12) << seed;
  }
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
  expect_gradient_matches([&](const torch::Tensor& x) { return self_consistency_loss(x, target); },
                          rnd({2, 3, 4, 4}, 9));
  const torch::Tensor mask = torch::rand({2, 1, 4, 4}, torch::kFloat64);
  expect_gradient_matches([&](const torch::Tensor& x) { return sparsity_loss(x, mask); },
                          rnd({2, 3, 4, 4}, 10, 0.3, 0.5));
  Features style;
  for (int k = 0; k < 4; ++k) style[std::size_t(k)] = rnd({2, 3, 5, 5}, 20 + k, 2.0);
  expect_gradient_matches(
      [&](const torch::Tensor& x) {
        Features f = {x, x * 2.0, x.pow(2), x * x.sigmoid()};
        return style_loss(f, style);
      },
      rnd({2, 3, 5, 5}, 11));
  const torch::Tensor target_ink = (torch::rand({2, 1, 4, 4}, torch::kFloat64) < 0.3).to(torch::kFloat64);
  const torch::Tensor far = torch::rand({2, 1, 4, 4}, torch::kFloat64) * (1.0 - target_ink);
  // Tolerance 0 keeps the maximum pooling out: its subgradient is not a derivative at ties.
  expect_gradient_matches([&](const torch::Tensor& x) { return paired_loss(x, target_ink, far, 0); },
                          rnd({2, 3, 4, 4}, 14, 0.2, 0.5));
  // AdaIN itself, through the content features.
  const Moments s = channel_moments(rnd({1, 3, 4, 4}, 12, 2.0, 1.0));
  expect_gradient_matches([&](const torch::Tensor& x) { return adain(x, s).pow(3).mean(); }, rnd({1, 3, 4, 4}, 13));
}

}  // namespace
}  // namespace aisketch
