// The trainers on tiny sets (a random small encoder, the project's synthetic faces, drawn style
// sketches): a few steps lower the loss, a resumed run ends exactly where an uninterrupted one does,
// the exported weights drive the synthesizers, and bad weights or styles are refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "vision/face_landmarks.hpp"
#include "vision/safetensors_writer.hpp"
#include "vision/synthesis/adain_synthesizer.hpp"
#include "vision/synthesis/adain_training.hpp"
#include "vision/synthesis/brow_synthesizer.hpp"
#include "vision/synthesis/brow_training.hpp"
#include "vision/synthesis/training_set.hpp"
#include "vision/xdog_synthesizer.hpp"
#include "tests/support/random_vgg.hpp"
#include "tests/support/synthetic_photos.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

cv::Mat drawn_sketch(int size, int seed) {
  cv::Mat s(size, size, CV_8UC1, cv::Scalar(255));
  cv::RNG rng{uint64_t(seed)};
  for (int i = 0; i < 12; ++i)
    cv::line(s, {rng.uniform(0, size), rng.uniform(0, size)}, {rng.uniform(0, size), rng.uniform(0, size)},
             cv::Scalar(0), rng.uniform(1, 4));
  cv::circle(s, {size / 2, size / 2}, size / 5, cv::Scalar(0), 2);
  return s;
}

// Column `name` of a trainer's loss.csv, rows where it is set.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::ifstream in(csv);
  std::string line, cell;
  std::getline(in, line);
  std::stringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i)
    if (cell == name) index = i;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    for (int i = 0; std::getline(ss, cell, ','); ++i)
      if (i == index && !cell.empty()) out.push_back(std::stod(cell));
  }
  return out;
}

class SynthesisTraining : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(testing::temp_dir("synthesis-training"));
    encoder_ = testing::write_random_vgg(*dir_ / "encoder.safetensors", {4, 8, 8, 16});
    for (int i = 0; i < 3; ++i) {
      const fs::path p = *dir_ / ("face" + std::to_string(i) + ".png");
      cv::imwrite(p.string(), testing::synthetic_face(0.5, uint32_t(11 + i)).photo);
      photos_.push_back(p);
      const fs::path s = *dir_ / ("style" + std::to_string(i) + ".png");
      cv::imwrite(s.string(), drawn_sketch(96, i));
      styles_.push_back(s);
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }

  static AdainTrainingSettings settings(const std::string& run, int steps) {
    AdainTrainingSettings s;
    s.encoder = encoder_;
    s.content_photos = photos_;
    s.style_sketches = styles_;
    s.export_styles = {{"drawn", {styles_[0], styles_[1]}}};
    s.output_dir = *dir_ / run;
    s.cache_dir = *dir_ / "cache";
    s.crop = 64, s.batch = 2, s.steps = steps, s.learning_rate = 1e-3, s.threads = 1;
    s.log_every = 5, s.checkpoint_every = 5, s.validation_every = 10, s.validation_fraction = 0.3,
    s.validation_photos = 1;
    return s;
  }

  static fs::path* dir_;
  static std::string encoder_;
  static std::vector<fs::path> photos_, styles_;
};

fs::path* SynthesisTraining::dir_ = nullptr;
std::string SynthesisTraining::encoder_;
std::vector<fs::path> SynthesisTraining::photos_, SynthesisTraining::styles_;

TEST_F(SynthesisTraining, AFewStepsLowerTheLossAndWriteEveryArtefact) {
  const auto s = settings("lowers", 40);
  const TrainingOutcome o = train_adain(s);
  EXPECT_TRUE(o.finished);
  EXPECT_EQ(o.last_step, 40);
  const std::vector<double> total = column(s.output_dir / "loss.csv", "total");
  ASSERT_EQ(total.size(), 8u);
  EXPECT_LT(total.back(), 0.7 * total.front());
  EXPECT_EQ(column(s.output_dir / "loss.csv", "val_total").size(), 4u);
  for (const char* f : {"model.safetensors", "loss.png", "loss.svg", "loss.gp", "validation.jpg",
                        "validation/step_000040.jpg", "checkpoint/adam.pt"})
    EXPECT_TRUE(fs::exists(s.output_dir / f)) << f;
  EXPECT_FALSE(fs::exists(s.output_dir / "exports"));  // kept only when asked

  // The exported model drives the synthesizer: any size in, the same size out, gray sketch.
  AdainSynthesizerOptions so;
  so.encoder_path = encoder_, so.model_path = o.weights.string();
  const auto synth = AdainSynthesizer::load(so);
  ASSERT_EQ(synth->style_count(), 1);
  EXPECT_EQ(synth->style_name(0), "drawn");
  const cv::Mat out = synth->synthesize(testing::synthetic_face(0.2).photo, 0);
  EXPECT_EQ(out.type(), CV_8UC1);
  EXPECT_EQ(out.size(), testing::synthetic_face(0.2).photo.size());
  const cv::Mat odd = synth->synthesize(cv::Mat(37, 53, CV_8UC3, cv::Scalar(90, 120, 200)), 0);
  EXPECT_EQ(odd.size(), cv::Size(53, 37));
  // The scale changes what the network sees, never the size that comes back; out of range is refused.
  for (const double k : {0.5, 1.0, 2.0, 3.0}) {
    so.scale = k;
    EXPECT_EQ(AdainSynthesizer::load(so)->synthesize(cv::Mat(37, 53, CV_8UC3, cv::Scalar(90, 120, 200)), 0).size(),
              cv::Size(53, 37))
        << k;
  }
  so.scale = 1.0;
  EXPECT_GT(cv::norm(AdainSynthesizer::load(so)->synthesize(testing::synthetic_face(0.2).photo, 0), out, cv::NORM_L1),
            0.0);
  for (const double k : {0.0, -1.0, 10.0, std::nan("")}) {
    so.scale = k;
    EXPECT_THROW(AdainSynthesizer::load(so), InputError) << k;
  }
  EXPECT_EQ(synth->add_style(styles_[2].string()), 1);
  EXPECT_EQ(synth->style_count(), 2);
}

// keep_exports_from keeps a copy of each export from that step on, byte for byte the model file of
// that step, so late exports can be averaged after the run.
TEST_F(SynthesisTraining, KeptExportsAreTheModelFileOfEachLateCheckpoint) {
  auto s = settings("kept", 20);
  s.keep_exports_from = 10;
  const TrainingOutcome o = train_adain(s);
  std::vector<std::string> kept;
  for (const auto& e : fs::directory_iterator(s.output_dir / "exports")) kept.push_back(e.path().filename().string());
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, (std::vector<std::string>{"step-000010.safetensors", "step-000015.safetensors",
                                            "step-000020.safetensors"}));
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(s.output_dir / "exports" / "step-000020.safetensors"), bytes(o.weights));
  EXPECT_NE(bytes(s.output_dir / "exports" / "step-000010.safetensors"), bytes(o.weights));
}

// Paired supervision: the artist's sketch (here the photo's own dark edges, framed as the photo) is
// carried into the aligned frame, and a few steps toward it lower the paired term.
TEST_F(SynthesisTraining, PairedTrainingLowersThePairedLoss) {
  auto s = settings("paired", 40);
  for (std::size_t i = 0; i < photos_.size(); ++i) {
    cv::Mat gray, edges;
    cv::cvtColor(cv::imread(photos_[i].string()), gray, cv::COLOR_BGR2GRAY);
    cv::Canny(gray, edges, 40, 120);
    cv::dilate(edges, edges, cv::Mat());
    const fs::path sketch = *dir_ / ("artist" + std::to_string(i) + ".png");
    cv::imwrite(sketch.string(), 255 - edges);
    s.paired.emplace_back(photos_[i], sketch);
  }
  s.weights.paired = 10, s.paired_share = 1.0, s.paired_tolerance_px = 2;
  const TrainingOutcome o = train_adain(s);
  EXPECT_TRUE(o.finished);
  const std::vector<double> paired = column(s.output_dir / "loss.csv", "paired");
  ASSERT_EQ(paired.size(), 8u);
  for (double v : paired) EXPECT_TRUE(std::isfinite(v) && v >= 0);
  EXPECT_LT(paired.back(), 0.9 * paired.front());
}

TEST(AlignSketch, ASketchFramedAsThePhotoLandsWhereTheAlignmentPutsThePhoto) {
  cv::RNG rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const cv::Size photo(rng.uniform(200, 400), rng.uniform(200, 400)), aligned(160, 200);
    const double k = rng.uniform(0.3, 0.7), a = rng.uniform(-0.3, 0.3);
    const cv::Matx23d to_aligned(k * std::cos(a), -k * std::sin(a), rng.uniform(0.0, 40.0), k * std::sin(a),
                                 k * std::cos(a), rng.uniform(0.0, 40.0));
    const cv::Point2d dot(rng.uniform(0.3, 0.7) * photo.width, rng.uniform(0.3, 0.7) * photo.height);
    // The artist drew at twice the photo's size: a dot of radius 12 there, 6 on the photo.
    cv::Mat sketch(photo.height * 2, photo.width * 2, CV_8UC1, cv::Scalar(255));
    cv::circle(sketch, dot * 2, 12, cv::Scalar(0), cv::FILLED);
    const cv::Mat out = align_sketch(sketch, photo, to_aligned, aligned);
    ASSERT_EQ(out.size(), aligned);
    const cv::Point2d want = to_aligned * cv::Vec3d(dot.x, dot.y, 1.0);
    if (want.x < 8 || want.y < 8 || want.x > aligned.width - 8 || want.y > aligned.height - 8) continue;
    const cv::Moments m = cv::moments(out < 128, true);
    ASSERT_GT(m.m00, 0) << trial;
    EXPECT_NEAR(m.m10 / m.m00, want.x, 1.0) << trial;
    EXPECT_NEAR(m.m01 / m.m00, want.y, 1.0) << trial;
    EXPECT_NEAR(m.m00, CV_PI * 36 * k * k, 0.35 * CV_PI * 36 * k * k + 4) << trial;
  }
}

TEST_F(SynthesisTraining, AResumedRunEndsExactlyWhereAnUninterruptedOneDoes) {
  const TrainingOutcome whole = train_adain(settings("whole", 12));
  auto first = settings("resumed", 7);  // stops between checkpoints: resumes from step 5
  train_adain(first);
  const TrainingOutcome rest = train_adain(settings("resumed", 12));
  EXPECT_EQ(rest.first_step, 7);
  const SafetensorsFile a = read_safetensors(whole.weights.string()), b = read_safetensors(rest.weights.string());
  ASSERT_EQ(a.tensors.size(), b.tensors.size());
  for (const auto& [name, t] : a.tensors) {
    const auto& u = b.at(name).values;
    for (std::size_t i = 0; i < t.values.size(); ++i) ASSERT_NEAR(t.values[i], u[i], 1e-5f) << name << "[" << i << "]";
  }
  // The log has every logged step once, in order.
  std::ifstream in(fs::path(settings("resumed", 12).output_dir) / "loss.csv");
  std::string line;
  std::vector<int> steps;
  std::getline(in, line);
  while (std::getline(in, line)) steps.push_back(std::stoi(line.substr(0, line.find(','))));
  EXPECT_EQ(steps, (std::vector<int>{5, 7, 10, 12}));
}

TEST_F(SynthesisTraining, BadWeightsAndStylesAreRefusedByName) {
  const TrainingOutcome o = train_adain(settings("refusals", 2));
  AdainSynthesizerOptions so;
  so.encoder_path = encoder_, so.model_path = o.weights.string();
  // Truncated.
  std::ifstream in(o.weights, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string cut = (*dir_ / "cut.safetensors").string();
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  so.model_path = cut;
  EXPECT_THROW(AdainSynthesizer::load(so), std::runtime_error);
  // A tensor of the wrong shape: the message names it.
  SafetensorsFile f = read_safetensors(o.weights.string());
  TensorData& conv33 = f.tensors["conv33.weight"];
  conv33.shape = {conv33.shape[0], 1, 1, int64_t(conv33.values.size() / std::size_t(conv33.shape[0]))};
  const std::string bad = (*dir_ / "bad.safetensors").string();
  write_safetensors(bad, f.tensors, f.metadata);
  so.model_path = bad;
  try {
    AdainSynthesizer::load(so);
    ADD_FAILURE() << "a misshapen tensor was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("conv33.weight"), std::string::npos) << e.what();
  }
  // Not a model at all, and an encoder of another width.
  so.model_path = encoder_;
  EXPECT_THROW(AdainSynthesizer::load(so), std::runtime_error);
  so.model_path = o.weights.string();
  so.encoder_path = testing::write_random_vgg(*dir_ / "wide.safetensors", {8, 8, 8, 32});
  EXPECT_THROW(AdainSynthesizer::load(so), std::runtime_error);
  so.encoder_path = encoder_;
  // Styles: blank, tiny and missing are refused; a huge one is scaled down and works.
  const auto synth = AdainSynthesizer::load(so);
  const std::string blank = (*dir_ / "blank.png").string(), tiny = (*dir_ / "tiny.png").string(),
                    huge = (*dir_ / "huge.png").string();
  cv::imwrite(blank, cv::Mat(200, 200, CV_8UC1, cv::Scalar(255)));
  cv::imwrite(tiny, drawn_sketch(12, 1));
  cv::imwrite(huge, drawn_sketch(4000, 2));
  EXPECT_THROW(synth->add_style(blank), InputError);
  EXPECT_THROW(synth->add_style(tiny), InputError);
  EXPECT_THROW(synth->add_style((*dir_ / "absent.png").string()), InputError);
  EXPECT_EQ(synth->add_style(huge), 1);
}

TEST_F(SynthesisTraining, EyebrowNetworkLearnsTheBrowPatches) {
  BrowTrainingSettings s;
  const XdogSynthesizer xdog;
  for (int i = 0; i < 6; ++i) {
    const cv::Mat photo = testing::synthetic_face(0.6, uint32_t(30 + i)).photo;
    const fs::path p = *dir_ / "brows" / "photos" / (std::to_string(i) + ".png"),
                   k = *dir_ / "brows" / "sketches" / (std::to_string(i) + ".png");
    fs::create_directories(p.parent_path()), fs::create_directories(k.parent_path());
    cv::imwrite(p.string(), photo);
    cv::imwrite(k.string(), xdog.synthesize(photo, 0));
    s.pairs.emplace_back(p, k);
  }
  s.output_dir = *dir_ / "brow-run";
  s.batch = 4, s.steps = 40, s.base_channels = 8, s.threads = 1, s.log_every = 5, s.checkpoint_every = 20,
  s.validation_every = 20, s.holdout = 0.34;
  const BrowTrainingOutcome o = train_brows(s);
  EXPECT_TRUE(o.finished);
  EXPECT_EQ(o.train_patches + o.held_out_patches, 12);
  EXPECT_EQ(o.held_out_patches, 4);
  const std::vector<double> l1 = column(s.output_dir / "loss.csv", "g_l1");
  ASSERT_EQ(l1.size(), 8u);
  EXPECT_LT(l1.back(), l1.front());
  // The exported generator sketches both brows of a face inside their boxes.
  const auto brows = BrowSynthesizer::load(o.weights.string());
  const auto face = testing::synthetic_face(1.0, 50);
  const auto lm = FaceLandmarker().detect(face.photo);
  ASSERT_TRUE(lm.has_value());
  const auto sketches = brows->sketch_brows(face.photo, *lm);
  for (const auto& b : sketches) {
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(b->sketch.size(), b->region.size());
    EXPECT_EQ(b->sketch.type(), CV_8UC1);
  }
  EXPECT_LT(sketches[0]->region.x, sketches[1]->region.x);
  EXPECT_THROW(BrowSynthesizer::load(encoder_), std::runtime_error);
}

}  // namespace
}  // namespace aisketch
