// The two runtimes of the AdaIN network hold each other to the same sketch: oneDNN
// (vision/dnn, what `draw` uses) against libtorch (vision/synthesis, the trainer and reference), with the
// committed encoder and decoder, on the demo portrait and on random photos; the encoder's features agree
// to float rounding. Bad files get the same refusals from the dnn side.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <torch/torch.h>

#include "core/input_error.hpp"
#include "support/test_paths.hpp"
#include "vision/dnn/dnn_adain_synthesizer.hpp"
#include "vision/safetensors_reader.hpp"
#include "vision/safetensors_writer.hpp"
#include "vision/synthesis/adain_synthesizer.hpp"
#include "vision/synthesis/vgg_encoder.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

AdainSynthesizerOptions committed(double scale) {
  AdainSynthesizerOptions o;
  o.encoder_path = testing::data_dir() + "/models/cd-vgg19-16x/encoder4_distilled.safetensors";
  o.model_path = testing::data_dir() + "/models/adain_sketch.safetensors";
  o.scale = scale;
  return o;
}

cv::Mat demo_portrait() {
  cv::Mat img = cv::imread(testing::data_dir() + "/fixtures/demo_portrait.png", cv::IMREAD_COLOR);
  EXPECT_FALSE(img.empty());
  return img;
}

// Share of pixels that differ, and the largest difference in gray levels.
std::pair<double, int> difference(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  cv::Mat d;
  cv::absdiff(a, b, d);
  double largest = 0;
  cv::minMaxLoc(d, nullptr, &largest);
  return {double(cv::countNonZero(d)) / double(d.total()), int(largest)};
}

TEST(DnnSynthesis, TheEncodersFeaturesAgreeWithLibtorchs) {
  const auto o = committed(1.0);
  const auto dnn = DnnAdainSynthesizer::load(o);
  const VggEncoder torch_encoder = VggEncoder::load(o.encoder_path);
  cv::Mat photo;
  cv::resize(demo_portrait(), photo, {256, 256}, 0, 0, cv::INTER_AREA);
  const cv::Mat a = dnn->relu4_1(photo);           // 1×C×32×32
  const cv::Mat b = torch_encoder.relu4_1(photo);  // C×(32·32)
  ASSERT_EQ(a.size[1], b.rows);
  ASSERT_EQ(std::size_t(a.size[2]) * std::size_t(a.size[3]), std::size_t(b.cols));
  const cv::Mat flat(b.rows, b.cols, CV_32F, const_cast<float*>(a.ptr<float>()));
  double largest = 0;
  cv::minMaxLoc(cv::abs(b), nullptr, &largest);
  EXPECT_LT(cv::norm(flat, b, cv::NORM_INF), 1e-4 * std::max(1.0, largest));
}

TEST(DnnSynthesis, BothRuntimesDrawTheSameSketchOfTheDemoPortrait) {
  for (const double scale : {1.0, 1.5}) {
    const auto o = committed(scale);
    const auto dnn = DnnAdainSynthesizer::load(o);
    const auto ref = AdainSynthesizer::load(o);
    ASSERT_EQ(dnn->style_count(), ref->style_count());
    const cv::Mat photo = demo_portrait();
    for (int style = 0; style < dnn->style_count(); ++style) {
      EXPECT_EQ(dnn->style_name(style), ref->style_name(style));
      const cv::Mat a = dnn->synthesize(photo, style), b = ref->synthesize(photo, style);
      const auto [share, largest] = difference(a, b);
      EXPECT_LT(share, 1e-3) << "scale " << scale << " style " << style;
      EXPECT_LE(largest, 1) << "scale " << scale << " style " << style;
    }
  }
}

TEST(DnnSynthesis, BothRuntimesAgreeOnRandomPhotosOfAnySize) {
  const auto o = committed(1.0);
  const auto dnn = DnnAdainSynthesizer::load(o);
  const auto ref = AdainSynthesizer::load(o);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 6; ++trial) {
    const int w = 24 + int(rng() % 90), h = 24 + int(rng() % 90);
    cv::Mat photo(h, w, CV_8UC3);
    cv::randu(photo, 0, 256);
    cv::GaussianBlur(photo, photo, {0, 0}, 1.0 + double(rng() % 3));
    const cv::Mat a = dnn->synthesize(photo, trial % dnn->style_count());
    EXPECT_EQ(a.size(), photo.size());
    EXPECT_EQ(a.type(), CV_8UC1);
    const auto [share, largest] = difference(a, ref->synthesize(photo, trial % dnn->style_count()));
    EXPECT_LT(share, 5e-3) << w << "×" << h;
    EXPECT_LE(largest, 1) << w << "×" << h;
  }
}

TEST(DnnSynthesis, AStyleFromASketchMatchesLibtorchs) {
  auto o = committed(1.0);
  const auto dnn = DnnAdainSynthesizer::load(o);
  const auto ref = AdainSynthesizer::load(o);
  const fs::path dir = testing::temp_dir("dnn_style");
  cv::Mat sketch(200, 160, CV_8UC1, cv::Scalar(255));
  cv::circle(sketch, {80, 100}, 50, cv::Scalar(0), 3);
  cv::line(sketch, {20, 20}, {140, 180}, cv::Scalar(0), 2);
  const std::string file = (dir / "ring.png").string();
  cv::imwrite(file, sketch);
  const int a = dnn->add_style(file), b = ref->add_style(file);
  EXPECT_EQ(a, b);
  EXPECT_EQ(dnn->style_name(a), "ring");
  cv::Mat photo;
  cv::resize(demo_portrait(), photo, {200, 200}, 0, 0, cv::INTER_AREA);
  const auto [share, largest] = difference(dnn->synthesize(photo, a), ref->synthesize(photo, b));
  EXPECT_LT(share, 1e-3);
  EXPECT_LE(largest, 1);
  EXPECT_THROW(dnn->add_style((dir / "missing.png").string()), std::exception);
  EXPECT_THROW(dnn->synthesize(photo, 99), std::out_of_range);
  EXPECT_THROW(dnn->synthesize(cv::Mat(), 0), std::invalid_argument);
}

TEST(DnnSynthesis, BadFilesAreRefusedNamingTheFileAndTheTensor) {
  const fs::path dir = testing::temp_dir("dnn_bad");
  auto o = committed(1.0);
  auto message = [&](const AdainSynthesizerOptions& opts) {
    try {
      DnnAdainSynthesizer::load(opts);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  // The decoder given as the encoder, and the encoder as the model.
  auto swapped = o;
  std::swap(swapped.encoder_path, swapped.model_path);
  EXPECT_NE(message(swapped).find("conv0"), std::string::npos) << message(swapped);
  // A model without one decoder layer.
  SafetensorsFile model = read_safetensors(o.model_path);
  model.tensors.erase("conv22.bias");
  const std::string cut = (dir / "cut.safetensors").string();
  write_safetensors(cut, model.tensors, model.metadata);
  auto c = o;
  c.model_path = cut;
  EXPECT_NE(message(c).find("conv22"), std::string::npos) << message(c);
  // A model that is not one.
  auto m = model.metadata;
  m["format"] = "something-else";
  const std::string other = (dir / "other.safetensors").string();
  write_safetensors(other, read_safetensors(o.model_path).tensors, m);
  c.model_path = other;
  EXPECT_NE(message(c).find("not an AiSketch AdaIN model"), std::string::npos) << message(c);
  c.model_path = (dir / "absent.safetensors").string();
  EXPECT_NE(message(c).find("absent.safetensors"), std::string::npos) << message(c);
  for (const double k : {0.0, 10.0, std::nan("")}) {
    auto s = o;
    s.scale = k;
    EXPECT_THROW(DnnAdainSynthesizer::load(s), InputError) << k;
  }
}

}  // namespace
}  // namespace aisketch
