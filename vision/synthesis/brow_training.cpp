#include "vision/synthesis/brow_training.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "io/image_file.hpp"
#include "vision/safetensors_writer.hpp"
#include "vision/sketch_postprocess.hpp"
#include "vision/synthesis/brow_model_file.hpp"
#include "vision/synthesis/brow_networks.hpp"
#include "vision/synthesis/brow_patches.hpp"
#include "vision/memory_reuse.hpp"
#include "vision/synthesis/torch_tensors.hpp"
#include "vision/synthesis/training_log.hpp"
#include "vision/synthesis/training_pace.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

struct PatchPair {
  cv::Mat photo;   // CV_32F in [−1, 1]
  cv::Mat sketch;  // CV_32F, −1 ink, +1 paper
};

torch::Tensor stack(const std::vector<cv::Mat>& mats) {
  std::vector<torch::Tensor> t;
  for (const cv::Mat& m : mats)
    t.push_back(torch::from_blob(const_cast<float*>(m.ptr<float>()), {1, 1, m.rows, m.cols}, torch::kFloat32).clone());
  return torch::cat(t);
}

// Both brows of every pair whose photo has a face: (normalized photo patch, binarized sketch patch).
std::vector<std::vector<PatchPair>> cut_pairs(const BrowTrainingSettings& st, std::vector<std::string>& skipped,
                                              const std::function<void(const TrainingProgress&)>& progress) {
  FaceDetectorOptions options;
  options.min_face_px = 40;  // CUFS faces are about 120 px wide
  const FaceLandmarker landmarker(options);
  std::vector<std::vector<PatchPair>> out;
  for (std::size_t i = 0; i < st.pairs.size(); ++i) {
    if (progress) progress({int(i + 1), int(st.pairs.size()), 0, 0, 0, "data"});
    const cv::Mat photo = read_image_file(st.pairs[i].first.string(), {kInputLimits.max_megapixels, true});
    const cv::Mat sketch = read_image_file(st.pairs[i].second.string(), {kInputLimits.max_megapixels, false});
    const auto lm = landmarker.detect(photo);
    if (!lm || photo.size() != sketch.size()) {
      skipped.push_back(st.pairs[i].first.string());
      continue;
    }
    std::vector<PatchPair> face;
    for (int brow = 0; brow < 2; ++brow) {
      const cv::Rect box = brow_box(*lm, brow);
      cv::Mat s;
      binary_picture(cut_patch(sketch, box, st.patch), 0.5).convertTo(s, CV_32F, 2.0 / 255.0, -1.0);
      face.push_back({normalize_photo_patch(cut_patch(photo, box, st.patch)), s});
    }
    out.push_back(std::move(face));
  }
  return out;
}

// Ink F-score at 1 px tolerance between two ±1 patches (−1 ink).
double ink_f(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat ia = a < 0, ib = b < 0;
  cv::Mat da, db;
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::dilate(ia, da, k), cv::dilate(ib, db, k);
  const double na = cv::countNonZero(ia), nb = cv::countNonZero(ib);
  if (na == 0 && nb == 0) return 1.0;
  const double precision = na > 0 ? cv::countNonZero(ia & db) / na : 0,
               recall = nb > 0 ? cv::countNonZero(ib & da) / nb : 0;
  return precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0;
}

cv::Mat to_u8(const cv::Mat& f) {
  cv::Mat u;
  f.convertTo(u, CV_8U, 127.5, 127.5);
  return u;
}

// The step training goes on from: a checkpoint's (both networks and both optimizers restored), else 0.
int resume_brows(BrowGenerator& g, PatchDiscriminator& d, torch::optim::Adam& g_opt, torch::optim::Adam& d_opt,
                 const fs::path& ckpt) {
  const fs::path state_path = ckpt / "state.json";
  if (!fs::exists(state_path)) return 0;
  std::ifstream in(state_path);
  const int step = nlohmann::json::parse(in).at("step").get<int>();
  torch_io::load_module_tensors(*g, read_safetensors((ckpt / "generator.safetensors").string()), "eyebrow checkpoint");
  torch_io::load_module_tensors(*d, read_safetensors((ckpt / "discriminator.safetensors").string()),
                                "eyebrow checkpoint");
  torch::load(g_opt, (ckpt / "g_adam.pt").string());
  torch::load(d_opt, (ckpt / "d_adam.pt").string());
  return step;
}

// The held-out patches' mean ink F of the generator's output out against the artist's brows, with the
// first 8 as photo | ours | theirs rows, twice the size, in png.
double held_out_f(const torch::Tensor& out, const std::vector<cv::Mat>& vp, const std::vector<cv::Mat>& vs,
                  const fs::path& png) {
  double f = 0;
  std::vector<cv::Mat> rows;
  for (int64_t i = 0; i < out.size(0); ++i) {
    const torch::Tensor o = out[i][0].contiguous();
    const cv::Mat om(int(o.size(0)), int(o.size(1)), CV_32F, o.data_ptr<float>());
    f += ink_f(om, vs[std::size_t(i)]);
    if (rows.size() < 8) {
      cv::Mat row;
      cv::hconcat(std::vector<cv::Mat>{to_u8(vp[std::size_t(i)]), to_u8(om.clone()), to_u8(vs[std::size_t(i)])}, row);
      rows.push_back(row);
    }
  }
  cv::Mat grid;
  cv::vconcat(rows, grid);
  cv::resize(grid, grid, {}, 2, 2, cv::INTER_NEAREST);
  write_image_file(png.string(), grid);
  return f / double(out.size(0));
}

// A training batch: random pairs, each mirrored at random, as photo and sketch tensors.
std::pair<torch::Tensor, torch::Tensor> random_batch(const std::vector<PatchPair>& train, int batch,
                                                     std::mt19937& rng) {
  std::vector<cv::Mat> bp, bs;
  for (int i = 0; i < batch; ++i) {
    const PatchPair& p = train[rng() % train.size()];
    cv::Mat a = p.photo, b = p.sketch;
    if (rng() & 1) cv::flip(a, a, 1), cv::flip(b, b, 1);
    bp.push_back(a), bs.push_back(b);
  }
  return {stack(bp), stack(bs)};
}

// The held-out faces: a shuffled share (holdout, at least one), every patch of a face on one side.
void split_faces(std::vector<std::vector<PatchPair>>& faces, const BrowTrainingSettings& st,
                 std::vector<PatchPair>& train, std::vector<PatchPair>& val) {
  std::mt19937 split_rng(st.seed);
  std::shuffle(faces.begin(), faces.end(), split_rng);
  const std::size_t held = std::max<std::size_t>(1, std::size_t(std::lround(st.holdout * double(faces.size()))));
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (auto& p : faces[i]) (i < held ? val : train).push_back(std::move(p));
}

// The exported model's metadata: step, data and held-out scores, and the settings.
std::map<std::string, std::string> brow_meta(const BrowTrainingSettings& st, int step, std::size_t train_patches,
                                             std::size_t held_out_patches, const BrowTrainingOutcome& outcome) {
  return {{"step", std::to_string(step)},
          {"train_patches", std::to_string(train_patches)},
          {"held_out_patches", std::to_string(held_out_patches)},
          {"held_out_l1", std::to_string(outcome.held_out_l1)},
          {"held_out_f", std::to_string(outcome.held_out_f)},
          {"l1_weight", std::to_string(st.l1_weight)},
          {"learning_rate", std::to_string(st.learning_rate)},
          {"seed", std::to_string(st.seed)}};
}

}  // namespace

BrowTrainingOutcome train_brows(const BrowTrainingSettings& st,
                                const std::function<void(const TrainingProgress&)>& progress,
                                const std::function<bool()>& stop_requested) {
  if (st.pairs.empty()) throw InputError("eyebrow training needs photo/sketch pairs; none were found");
  reuse_freed_memory();
  torch::set_num_threads(std::max(1, st.threads));
  BrowTrainingOutcome outcome;
  fs::create_directories(st.output_dir / "checkpoint");
  auto faces = cut_pairs(st, outcome.skipped, progress);
  if (faces.size() < 4) throw InputError("fewer than four pairs have a detectable face");
  std::vector<PatchPair> train, val;
  split_faces(faces, st, train, val);
  outcome.train_patches = int(train.size()), outcome.held_out_patches = int(val.size());

  torch::manual_seed(st.seed);
  BrowGenerator g(st.base_channels);
  PatchDiscriminator d(st.base_channels);
  const auto adam_options = torch::optim::AdamOptions(st.learning_rate).betas({0.5, 0.999});
  torch::optim::Adam g_opt(g->parameters(), adam_options), d_opt(d->parameters(), adam_options);
  const fs::path ckpt = st.output_dir / "checkpoint", state_path = ckpt / "state.json";
  int step = resume_brows(g, d, g_opt, d_opt, ckpt);
  outcome.first_step = step;

  std::vector<cv::Mat> vp, vs;
  for (const auto& p : val) vp.push_back(p.photo), vs.push_back(p.sketch);
  const torch::Tensor val_photo = stack(vp), val_sketch = stack(vs);
  TrainingLog log(st.output_dir / "loss.csv", {"d_loss", "g_gan", "g_l1", "val_l1", "val_f"}, step);

  auto validate = [&]() {
    torch::NoGradGuard no_grad;
    g->eval();
    const torch::Tensor out = g->forward(val_photo);
    g->train();
    outcome.held_out_l1 = torch::l1_loss(out, val_sketch).item<double>();
    outcome.held_out_f = held_out_f(out, vp, vs, st.output_dir / "validation.png");
  };
  auto save = [&]() {
    write_safetensors((ckpt / "generator.safetensors").string(), torch_io::module_tensors(*g));
    write_safetensors((ckpt / "discriminator.safetensors").string(), torch_io::module_tensors(*d));
    torch::save(g_opt, (ckpt / "g_adam.pt").string());
    torch::save(d_opt, (ckpt / "d_adam.pt").string());
    std::ofstream((state_path.string() + ".tmp")) << nlohmann::json{{"step", step}}.dump();
    fs::rename(state_path.string() + ".tmp", state_path);
    outcome.weights = st.output_dir / "brows.safetensors";
    save_brow_model(outcome.weights.string(), g, st.patch, brow_meta(st, step, train.size(), val.size(), outcome));
    log.plot(st.output_dir / "loss.png", "eyebrow pix2pix, step " + std::to_string(step));
  };

  TrainingPace pace(st.max_minutes, stop_requested);
  LossWindow window;
  g->train(), d->train();
  while (step < st.steps) {
    pace.start_step();
    std::mt19937 rng(st.seed * 7919u + unsigned(step));
    const auto [photo, sketch] = random_batch(train, st.batch, rng);
    const torch::Tensor fake = g->forward(photo);
    // Discriminator: real pairs → 1, generated → 0.
    const torch::Tensor real_logits = d->forward(photo, sketch), fake_logits = d->forward(photo, fake.detach());
    const torch::Tensor d_loss =
        0.5 * (torch::binary_cross_entropy_with_logits(real_logits, torch::ones_like(real_logits)) +
               torch::binary_cross_entropy_with_logits(fake_logits, torch::zeros_like(fake_logits)));
    d_opt.zero_grad();
    d_loss.backward();
    d_opt.step();
    // Generator: fool the discriminator and stay close to the artist's brow.
    const torch::Tensor judged = d->forward(photo, fake);
    const torch::Tensor g_gan = torch::binary_cross_entropy_with_logits(judged, torch::ones_like(judged));
    const torch::Tensor g_l1 = torch::l1_loss(fake, sketch);
    g_opt.zero_grad();
    (g_gan + st.l1_weight * g_l1).backward();
    g_opt.step();
    ++step;
    window.add({d_loss.item<double>(), g_gan.item<double>(), g_l1.item<double>()});
    pace.end_step();
    const bool val_due = (st.validation_every > 0 && step % st.validation_every == 0) || step == st.steps;
    if (step % st.log_every == 0 || val_due) {
      if (val_due) validate();
      std::vector<double> row = window.take();
      row.push_back(val_due ? outcome.held_out_l1 : std::nan(""));
      row.push_back(val_due ? outcome.held_out_f : std::nan(""));
      log.add(step, row);
    }
    if (progress)
      progress({step, st.steps, g_l1.item<double>(), pace.seconds_per_step(), pace.eta_s(st.steps - step), "train"});
    const bool stopped = pace.should_stop();
    if (step % st.checkpoint_every == 0 || step == st.steps || stopped) {
      if (!val_due) validate();
      save();
    }
    if (stopped) break;
  }
  if (outcome.first_step == step) validate(), save();
  outcome.weights = st.output_dir / "brows.safetensors";
  outcome.last_step = step;
  outcome.finished = step >= st.steps;
  return outcome;
}

}  // namespace aisketch
