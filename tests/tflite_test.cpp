// vision/segmentation: the TFLite reader refuses what is not a model (truncated, garbage, any byte of
// the real model flipped: refused or read, never a crash), the kernels follow TFLite's conventions
// on hand-computed cases, and the selfie segmentation finds the person: on the demo photo the face
// and hair are person and the backdrop is not, also with the backdrop repainted dark, light or busy.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "vision/face_parsing.hpp"
#include "vision/portrait_pipeline.hpp"
#include "vision/segmentation/selfie_segmenter.hpp"
#include "vision/xdog_synthesizer.hpp"
#include "vision/segmentation/tflite_interpreter.hpp"
#include "vision/segmentation/tflite_kernels.hpp"
#include "vision/segmentation/tflite_model.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

using namespace tflite;

std::string model_path() {
  return testing::data_dir() + "/models/mediapipe-selfie-segmentation/selfie_segmentation.tflite";
}

std::vector<uint8_t> model_bytes() {
  std::ifstream in(model_path(), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Tensor weights(std::vector<int> shape, std::vector<float> data) {
  Tensor t;
  t.shape = std::move(shape);
  t.data = std::move(data);
  t.constant = true;
  return t;
}

Blob ramp(int h, int w, int c) {
  Blob b(h, w, c);
  for (std::size_t i = 0; i < b.v.size(); ++i) b.v[i] = float(i);
  return b;
}

TEST(TfliteKernels, SamePaddingPutsTheOddPixelAfterAndValidPadsNothing) {
  Blob ones(4, 4, 1);
  std::fill(ones.v.begin(), ones.v.end(), 1.0f);
  const Tensor w = weights({1, 3, 3, 1}, std::vector<float>(9, 1.0f));
  const Blob same = conv2d(ones, w, nullptr, 2, 2, Padding::Same, Activation::None);
  ASSERT_EQ(same.h, 2);
  ASSERT_EQ(same.w, 2);
  EXPECT_EQ(same.v, (std::vector<float>{9, 6, 6, 4}));
  const Blob valid = conv2d(ones, w, nullptr, 1, 1, Padding::Valid, Activation::None);
  ASSERT_EQ(valid.h, 2);
  EXPECT_EQ(valid.v, (std::vector<float>{9, 9, 9, 9}));
  // Bias, several channels both ways (OHWI) and the fused ReLU.
  const Blob x = ramp(1, 1, 2);  // channels 0, 1
  const Tensor w2 = weights({2, 1, 1, 2}, {1, 2, -3, -4});
  const Tensor b2 = weights({2}, {0.5f, 1});
  EXPECT_EQ(conv2d(x, w2, &b2, 1, 1, Padding::Same, Activation::None).v, (std::vector<float>{2.5f, -3}));
  EXPECT_EQ(conv2d(x, w2, &b2, 1, 1, Padding::Same, Activation::Relu).v, (std::vector<float>{2.5f, 0}));
}

TEST(TfliteKernels, DepthwiseKeepsEachChannelApartWithItsMultiplier) {
  Blob x(1, 1, 2);
  x.v = {2, 3};
  // Multiplier 2: output channels 0, 1 from input 0, channels 2, 3 from input 1.
  const Tensor w = weights({1, 1, 1, 4}, {1, 10, 100, 1000});
  EXPECT_EQ(depthwise_conv2d(x, w, nullptr, 1, 1, Padding::Same, 2, Activation::None).v,
            (std::vector<float>{2, 20, 300, 3000}));
}

TEST(TfliteKernels, TransposeConvolutionSpreadsEachPixelOverItsWindow) {
  Blob x(1, 2, 1);
  x.v = {1, 2};
  const Tensor w = weights({1, 2, 2, 1}, {1, 2, 3, 4});
  const Tensor b = weights({1}, {0.5f});
  const Blob y = transpose_conv2d(x, w, &b, 2, 2, Padding::Same);
  ASSERT_EQ(y.h, 2);
  ASSERT_EQ(y.w, 4);
  EXPECT_EQ(y.v, (std::vector<float>{1.5f, 2.5f, 2.5f, 4.5f, 3.5f, 4.5f, 6.5f, 8.5f}));
}

TEST(TfliteKernels, PoolsResizesAndElementwiseOpsFollowTflite) {
  const Blob x = ramp(2, 2, 1);  // 0 1 / 2 3
  EXPECT_EQ(average_pool2d(x, 2, 2, 1, 1, Padding::Valid, Activation::None).v, (std::vector<float>{1.5f}));
  // SAME pooling averages only the pixels inside the image.
  EXPECT_EQ(average_pool2d(x, 2, 2, 1, 1, Padding::Same, Activation::None).v,
            (std::vector<float>{1.5f, 2.0f, 2.5f, 3.0f}));
  // Half-pixel centres: output x = 0 samples at -0.25 (clamped to the first pixel), x = 1 at 0.25.
  const Blob up = resize_bilinear(x, 4, 4, false, true);
  EXPECT_FLOAT_EQ(up.at(0, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(up.at(0, 1, 0), 0.25f);
  EXPECT_FLOAT_EQ(up.at(0, 3, 0), 1.0f);
  EXPECT_FLOAT_EQ(up.at(1, 1, 0), 0.25f + 0.5f);
  EXPECT_FLOAT_EQ(resize_bilinear(x, 3, 3, true, false).at(1, 1, 0), 1.5f) << "align corners: the centre";
  Blob gate(1, 1, 1);
  gate.v = {2};
  EXPECT_EQ(elementwise(x, gate, true, Activation::None).v, (std::vector<float>{0, 2, 4, 6}));
  EXPECT_EQ(elementwise(x, x, false, Activation::None).v, (std::vector<float>{0, 2, 4, 6}));
  Blob h(1, 1, 5);
  h.v = {-4, -3, 0, 1, 3};
  hard_swish(h);
  EXPECT_EQ(h.v, (std::vector<float>{-0.0f, -0.0f, 0, 4.0f / 6, 3}));
  Blob l(1, 1, 1);
  logistic(l);
  EXPECT_FLOAT_EQ(l.v[0], 0.5f);
}

TEST(TfliteModel, TheSelfieSegmentationModelReadsAsOneImageToOneMask) {
  const Model m = read_tflite_file(model_path());
  EXPECT_EQ(m.tensors[std::size_t(m.input)].shape, (std::vector<int>{1, 256, 256, 3}));
  EXPECT_EQ(m.tensors[std::size_t(m.output)].shape, (std::vector<int>{1, 256, 256, 1}));
  EXPECT_EQ(m.ops.size(), 136u) << "246 operators less the 110 that only widened float16 weights";
  EXPECT_EQ(m.ops.back().kind, OpKind::Logistic);
  EXPECT_NO_THROW(Interpreter(m, "selfie"));
}

TEST(TfliteModel, WhatIsNotAModelIsRefusedWithAMessageNeverACrash) {
  EXPECT_THROW(read_tflite({}, "empty"), InputError);
  EXPECT_THROW(read_tflite(std::vector<uint8_t>(64, 0xff), "garbage"), InputError);
  const std::vector<uint8_t> bytes = model_bytes();
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_THROW(read_tflite({bytes.begin(), bytes.begin() + 100}, "truncated"), InputError);
  EXPECT_THROW(read_tflite({bytes.begin(), bytes.begin() + long(bytes.size() / 2)}, "half"), InputError);
  EXPECT_THROW(read_tflite_file(testing::data_dir() + "/robots/uarm_swift_pro_v4.json"), InputError);
  EXPECT_THROW(SelfieSegmenter::load("/nonexistent/model.tflite"), InputError);
  // Any byte flipped in the structure (the first 4 kB and the operator tables at the end): read or
  // refused, and what is read still passes the interpreter's shape check or is refused by it.
  std::mt19937 rng(38);
  std::uniform_int_distribution<std::size_t> head(0, 4095), tail(bytes.size() - 20000, bytes.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  int refused = 0;
  for (int i = 0; i < 300; ++i) {
    std::vector<uint8_t> b = bytes;
    b[i % 2 ? head(rng) : tail(rng)] = uint8_t(value(rng));
    try {
      Interpreter(read_tflite(b, "flipped"), "flipped");
    } catch (const InputError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);
}

// The demo photo's face (skin), and two stretches of its backdrop clear of the hair (pixels of the
// 512 × 512 photo).
const cv::Rect kFace(205, 80, 60, 60);
const cv::Rect kBackdrop[] = {cv::Rect(0, 0, 140, 110), cv::Rect(330, 0, 90, 100)};

TEST(SelfieSegmentation, TheDemoPhotosFaceIsThePersonAndItsBackdropIsNot) {
  const auto seg = SelfieSegmenter::load(model_path());
  const cv::Mat photo = cv::imread(testing::data_dir() + "/fixtures/astronaut.jpg");
  ASSERT_EQ(photo.size(), cv::Size(512, 512));
  const cv::Mat p = seg->person_probability(photo);
  ASSERT_EQ(p.size(), photo.size());
  double lo, hi;
  cv::minMaxLoc(p, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_GT(cv::mean(p(kFace))[0], 0.9) << "the face";
  EXPECT_GT(cv::mean(p(cv::Rect(190, 45, 90, 25)))[0], 0.8) << "the top of the hair";
  for (const cv::Rect& r : kBackdrop) EXPECT_LT(cv::mean(p(r))[0], 0.1) << "the backdrop at " << r;
  // The mask is the probability at 0.5.
  const cv::Mat m = seg->person_mask(photo);
  EXPECT_EQ(cv::countNonZero(m != (p >= 0.5)), 0);
}

TEST(SelfieSegmentation, AFaceOnADarkALightOrABusyBackdropIsStillFoundAndTheBackdropIsNot) {
  const auto seg = SelfieSegmenter::load(model_path());
  const cv::Mat photo = cv::imread(testing::data_dir() + "/fixtures/astronaut.jpg");
  ASSERT_FALSE(photo.empty());
  std::mt19937 rng(38);
  std::uniform_int_distribution<int> c(0, 255), w(10, 40);
  for (const std::string backdrop : {"dark", "light", "busy"}) {
    cv::Mat img = photo.clone();
    for (const cv::Rect& r : kBackdrop) {
      if (backdrop == "dark") img(r).setTo(cv::Scalar(18, 16, 14));
      if (backdrop == "light") img(r).setTo(cv::Scalar(245, 245, 245));
      if (backdrop == "busy")
        for (int k = 0; k < 80; ++k) {
          const cv::Rect box(r.x + c(rng) % r.width, r.y + c(rng) % r.height, w(rng), w(rng));
          cv::rectangle(img, box & r, cv::Scalar(c(rng), c(rng), c(rng)), cv::FILLED);
        }
    }
    const cv::Mat p = seg->person_probability(img);
    EXPECT_GT(cv::mean(p(kFace))[0], 0.9) << backdrop << ": the face";
    for (const cv::Rect& r : kBackdrop) EXPECT_LT(cv::mean(p(r))[0], 0.15) << backdrop << ": the backdrop at " << r;
  }
}

TEST(SelfieSegmentation, ThePortraitsParsingTakesItsSilhouetteFromTheNetworkWhenGivenOne) {
  const cv::Mat photo = cv::imread(testing::data_dir() + "/fixtures/astronaut.jpg");
  PortraitOptions learned;
  learned.person_segmentation_model = model_path();
  PortraitPipeline with_net(learned, std::make_unique<XdogSynthesizer>()),
      with_grabcut(PortraitOptions{}, std::make_unique<XdogSynthesizer>());
  ASSERT_TRUE(with_net.options().parser.segmenter);
  EXPECT_FALSE(with_grabcut.options().parser.segmenter);
  const PortraitResult a = with_net.preprocess(photo), b = with_grabcut.preprocess(photo);
  ASSERT_FALSE(a.universal);
  ASSERT_EQ(a.classes.size(), a.aligned.size());
  // The silhouette is the network's (with the inner face forced in): where the two disagree, the
  // network's mask of the aligned photo decides.
  const cv::Mat net = with_net.options().parser.segmenter->person_mask(a.aligned), person = a.classes != kBackground;
  const double agree = double(cv::countNonZero(net == person)) / double(net.total());
  EXPECT_GT(agree, 0.97);
  EXPECT_GT(cv::countNonZero(person != (b.classes != kBackground)), 0) << "GrabCut's silhouette differs somewhere";
  EXPECT_EQ(a.classes.at<uint8_t>(5, 5), kBackground);
  EXPECT_THROW(parse_person_segmentation("magic"), InputError);
  EXPECT_EQ(parse_person_segmentation("grabcut"), PersonSegmentation::GrabCut);
  EXPECT_EQ(person_segmentation_name(PersonSegmentation::Learned), "learned");
  // A broken model file is the user's error, named, before anything runs.
  PortraitOptions broken;
  broken.person_segmentation_model = testing::data_dir() + "/robots/uarm_swift_pro_v4.json";
  EXPECT_THROW(PortraitPipeline(broken, std::make_unique<XdogSynthesizer>()), InputError);
}

}  // namespace
}  // namespace aisketch
