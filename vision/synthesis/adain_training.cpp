#include "vision/synthesis/adain_training.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "io/image_file.hpp"
#include "vision/safetensors_writer.hpp"
#include "vision/synthesis/adain.hpp"
#include "vision/synthesis/adain_model_file.hpp"
#include "vision/memory_reuse.hpp"
#include "vision/synthesis/style_moments.hpp"
#include "vision/synthesis/synthesis_losses.hpp"
#include "vision/synthesis/torch_tensors.hpp"
#include "vision/synthesis/training_log.hpp"
#include "vision/synthesis/training_pace.hpp"
#include "vision/synthesis/training_set.hpp"
#include "vision/synthesis/vgg_network.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

struct Batch {
  torch::Tensor content, mask, style;
  int paired = 0;                 // the first `paired` crops have a target
  torch::Tensor target_ink, far;  // paired×1×H×W
};

struct LossParts {
  torch::Tensor total, content, style, consistency, sparsity, paired;
};

cv::Mat scaled_to_train(const cv::Mat& img, double scale, int crop, int interpolation) {
  cv::Mat out = img;
  if (scale != 1.0) cv::resize(img, out, {}, scale, scale, interpolation);
  if (out.cols >= crop && out.rows >= crop) return out;
  const double s = double(crop) / std::min(out.cols, out.rows);
  cv::resize(out, out, {}, s, s, interpolation);
  return out;
}

// 0 on and beside the artist's lines, rising linearly to 1 at tolerance_px beyond (CV_32F).
cv::Mat far_from_lines(const cv::Mat& target, int tolerance_px) {
  cv::Mat dist, far;
  cv::distanceTransform(target, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);  // paper pixels: distance to the nearest ink
  dist.convertTo(far, CV_32F, 1.0 / std::max(1, tolerance_px), -1.0 / std::max(1, tolerance_px));
  cv::min(cv::max(far, 0.0), 1.0, far);
  return far;
}

class Sampler {
 public:
  Sampler(std::vector<ContentSample> content, std::vector<ContentSample> pairs, std::vector<cv::Mat> styles,
          const AdainTrainingSettings& st)
      : content_(std::move(content)),
        pairs_(std::move(pairs)),
        styles_(std::move(styles)),
        crop_(st.crop),
        share_(st.paired_share) {
    for (auto* set : {&content_, &pairs_})
      for (auto& c : *set) {
        c.portrait = scaled_to_train(c.portrait, st.scale, crop_, cv::INTER_LINEAR);
        c.mask = scaled_to_train(c.mask, st.scale, crop_, cv::INTER_NEAREST);
        if (!c.target.empty()) {
          c.target = scaled_to_train(c.target, st.scale, crop_, cv::INTER_LINEAR);
          cv::threshold(c.target, c.target, 127, 255, cv::THRESH_BINARY);
          far_.push_back(far_from_lines(c.target, st.paired_tolerance_px));
        }
      }
    for (auto& s : styles_) s = scaled_to_train(s, 1.0, crop_, cv::INTER_LINEAR);
  }

  Batch batch(int n, std::mt19937& rng, SparsityKind sparsity) const {
    std::vector<torch::Tensor> c, m, s, t, f;
    int paired = 0;
    for (int i = 0; i < n; ++i)
      if (!pairs_.empty() && (content_.empty() || std::uniform_real_distribution<double>(0, 1)(rng) < share_)) ++paired;
    for (int i = 0; i < n; ++i) {
      const bool is_pair = i < paired;
      const std::size_t k = rng() % (is_pair ? pairs_.size() : content_.size());
      const ContentSample& cs = is_pair ? pairs_[k] : content_[k];
      const cv::Rect r = random_rect(cs.portrait.size(), rng);
      const bool flip = rng() & 1;
      cv::Mat p = cs.portrait(r).clone(), mk = cs.mask(r).clone();
      if (flip) cv::flip(p, p, 1), cv::flip(mk, mk, 1);
      c.push_back(torch_io::image_tensor(p));
      m.push_back(sparsity == SparsityKind::global ? torch::ones({1, 1, crop_, crop_}) : torch_io::gray_tensor(mk));
      if (is_pair) {
        cv::Mat ink = cs.target(r) < 128, far = far_[k](r).clone();
        if (flip) cv::flip(ink, ink, 1), cv::flip(far, far, 1);
        t.push_back(torch_io::gray_tensor(ink));
        f.push_back(torch::from_blob(far.data, {1, 1, far.rows, far.cols}, torch::kFloat32).clone());
      }
      s.push_back(torch_io::image_tensor(style_crop(styles_[rng() % styles_.size()], rng)));
    }
    Batch b{torch::cat(c), torch::cat(m), torch::cat(s), paired, {}, {}};
    if (paired > 0) b.target_ink = torch::cat(t), b.far = torch::cat(f);
    return b;
  }

 private:
  cv::Rect random_rect(cv::Size size, std::mt19937& rng) const {
    return {int(rng() % unsigned(size.width - crop_ + 1)), int(rng() % unsigned(size.height - crop_ + 1)), crop_,
            crop_};
  }
  // A crop with some ink in it: blank paper says nothing about a style.
  cv::Mat style_crop(const cv::Mat& sketch, std::mt19937& rng) const {
    cv::Mat best;
    double best_ink = -1;
    for (int attempt = 0; attempt < 8; ++attempt) {
      cv::Mat c = sketch(random_rect(sketch.size(), rng));
      const double ink = 1.0 - cv::countNonZero(c) / double(c.total());
      if (ink > best_ink) best = c, best_ink = ink;
      if (ink >= 0.03) break;
    }
    return best.clone();
  }

  std::vector<ContentSample> content_, pairs_;
  std::vector<cv::Mat> far_;  // per pair
  std::vector<cv::Mat> styles_;
  int crop_;
  double share_;
};

// Scaled to fit an h×h cell, white around it, so grids of portraits of any aspect line up.
cv::Mat letterbox(const cv::Mat& img, int h) {
  const double s = double(h) / std::max(img.cols, img.rows);
  cv::Mat scaled, cell(h, h, img.type(), cv::Scalar::all(255));
  cv::resize(img, scaled, {}, s, s, cv::INTER_AREA);
  scaled.copyTo(cell(cv::Rect((h - scaled.cols) / 2, (h - scaled.rows) / 2, scaled.cols, scaled.rows)));
  return cell;
}

// The first pairs as the trainer sees them: the artist's lines in red over the aligned photo, so a
// misregistered pair is seen before it is trained on.
void write_pair_overlays(const std::vector<ContentSample>& pairs, const fs::path& path) {
  std::vector<cv::Mat> cells;
  for (std::size_t i = 0; i < pairs.size() && i < 8; ++i) {
    cv::Mat over = pairs[i].portrait.clone();
    over.setTo(cv::Scalar(0, 0, 255), pairs[i].target < 128);
    cells.push_back(letterbox(over, 256));
  }
  cv::Mat row;
  cv::hconcat(cells, row);
  write_image_file(path.string(), row);
}

LossParts compute_losses(const VggNetwork& f, SketchDecoder& g, const Batch& b, const AdainTrainingSettings& st) {
  torch::Tensor t;
  Features style_feats;
  {
    torch::NoGradGuard no_grad;
    style_feats = f.features(b.style);
    t = adain(f.relu4_1(b.content), channel_moments(style_feats[3]));
  }
  const torch::Tensor out = g->forward(t);
  const Features out_feats = f.features(out);
  LossParts p;
  p.content = content_loss(out_feats[3], t);
  p.style = style_loss(out_feats, style_feats);
  p.consistency =
      st.weights.consistency > 0 ? self_consistency_loss(g->forward(style_feats[3]), b.style) : torch::zeros({});
  p.sparsity =
      st.sparsity != SparsityKind::none && st.weights.sparsity > 0 ? sparsity_loss(out, b.mask) : torch::zeros({});
  p.paired = b.paired > 0 && st.weights.paired > 0 ? paired_loss(out.slice(0, 0, b.paired), b.target_ink, b.far,
                                                                 st.paired_tolerance_px, st.paired_missed_weight)
                                                   : torch::zeros({});
  p.total = st.weights.content * p.content + st.weights.style * p.style + st.weights.consistency * p.consistency +
            st.weights.sparsity * p.sparsity + st.weights.paired * p.paired;
  return p;
}

std::string sparsity_name(SparsityKind k) {
  return k == SparsityKind::none ? "none" : k == SparsityKind::global ? "global" : "compositional";
}

void check(const AdainTrainingSettings& s) {
  if (s.content_photos.empty()) throw InputError("training needs content photos; none were found");
  if (s.style_sketches.empty()) throw InputError("training needs style sketches; none were found");
  if (s.crop < 32 || s.crop % 8) throw InputError("crop must be a multiple of 8, at least 32");
  if (s.batch < 1 || s.steps < 1) throw InputError("batch and steps must be at least 1");
  if (s.export_styles.empty()) throw InputError("the model needs at least one exported style");
  if (s.scale < 0.25 || s.scale > 4) throw InputError("scale must be within [0.25, 4]");
  if (s.paired_share < 0 || s.paired_share > 1) throw InputError("paired share must be within [0, 1]");
}

// The exported model's metadata: the settings it was trained with and how much data it saw.
std::map<std::string, std::string> training_meta(const AdainTrainingSettings& st, std::size_t content_count,
                                                 std::size_t paired_count) {
  return {{"encoder", st.encoder.filename().string()},
          {"sparsity", sparsity_name(st.sparsity)},
          {"weights", nlohmann::json{{"content", st.weights.content},
                                     {"style", st.weights.style},
                                     {"consistency", st.weights.consistency},
                                     {"sparsity", st.weights.sparsity},
                                     {"paired", st.weights.paired}}
                          .dump()},
          {"crop", std::to_string(st.crop)},
          {"batch", std::to_string(st.batch)},
          {"learning_rate", std::to_string(st.learning_rate)},
          {"seed", std::to_string(st.seed)},
          {"content_photos", std::to_string(content_count)},
          {"paired_photos", std::to_string(paired_count)},
          {"scale", std::to_string(st.scale)},
          {"paired_tolerance_px", std::to_string(st.paired_tolerance_px)},
          {"paired_missed_weight", std::to_string(st.paired_missed_weight)},
          {"held_out_split", st.held_out_split.filename().string()},
          {"init_decoder", st.init_decoder.filename().string()}};
}

// The step training goes on from: a complete checkpoint's (decoder and Adam restored), else 0 from the
// initial decoder when one is given, else from scratch.
int resume_or_init(SketchDecoder& g, torch::optim::Adam& adam, const AdainTrainingSettings& st,
                   const fs::path& state_path, const fs::path& weights_path, const fs::path& adam_path) {
  if (fs::exists(state_path) && fs::exists(weights_path) && fs::exists(adam_path)) {
    std::ifstream in(state_path);
    const nlohmann::json state = nlohmann::json::parse(in);
    torch_io::load_module_tensors(*g, read_safetensors(weights_path.string()),
                                  "checkpoint '" + weights_path.string() + "'");
    torch::load(adam, adam_path.string());
    return state.at("step").get<int>();
  }
  if (!st.init_decoder.empty())
    torch_io::load_module_tensors(*g, read_safetensors(st.init_decoder.string()),
                                  "initial decoder '" + st.init_decoder.string() + "'");
  return 0;
}

// The validation picture: each held-out photo beside the decoder's sketch of it, one row each.
cv::Mat validation_grid(const VggNetwork& f, SketchDecoder& g, const std::vector<ContentSample>& val, const Moments& sm,
                        int photos) {
  std::vector<cv::Mat> rows;
  const int h = 256;
  for (int i = 0; i < std::min<int>(photos, int(val.size())); ++i) {
    const cv::Mat& photo = val[std::size_t(i)].portrait;
    const cv::Mat out = torch_io::to_gray_image(g->forward(adain(f.relu4_1(torch_io::image_tensor(photo)), sm)));
    cv::Mat bgr, row;
    cv::cvtColor(out, bgr, cv::COLOR_GRAY2BGR);
    cv::hconcat(letterbox(photo, h), letterbox(bgr, h), row);
    rows.push_back(row);
  }
  cv::Mat grid;
  cv::vconcat(rows, grid);
  return grid;
}

// The training data: the content photos (every k-th held out for validation), the paired photos
// with the paper's sketches (when their loss weighs), and the style sketches.
struct TrainingData {
  std::vector<ContentSample> train, val, pairs;
  std::vector<cv::Mat> styles;
  std::size_t content_count = 0, paired_count = 0;
};

TrainingData prepare_training_data(const AdainTrainingSettings& st,
                                   const std::function<void(const TrainingProgress&)>& progress,
                                   decltype(TrainingOutcome::skipped_photos)* skipped) {
  auto report = [&](TrainingProgress p) {
    if (progress) progress(p);
  };
  const fs::path cache = st.cache_dir.empty() ? st.output_dir / "cache" : st.cache_dir;
  std::vector<ContentSample> all = prepare_content(
      st.content_photos, cache,
      [&](std::size_t done, std::size_t total) {
        report({int(done), int(total), 0, 0, 0, "data"});
      },
      skipped);
  if (all.size() < 2) throw InputError("fewer than two content photos have a usable face");
  // Every k-th photo is held out for validation.
  const std::size_t every =
      std::max<std::size_t>(2, std::size_t(std::lround(1.0 / std::max(1e-3, st.validation_fraction))));
  std::vector<ContentSample> train, val;
  for (std::size_t i = 0; i < all.size(); ++i) (i % every == every / 2 ? val : train).push_back(std::move(all[i]));
  if (val.empty()) val.push_back(train.back());
  std::vector<ContentSample> pairs;
  if (!st.paired.empty() && st.weights.paired > 0) {
    pairs = prepare_pairs(
        st.paired, cache,
        [&](std::size_t done, std::size_t total) {
          report({int(done), int(total), 0, 0, 0, "pairs"});
        },
        skipped);
    if (pairs.empty()) throw InputError("none of the paired photos has a usable face");
    write_pair_overlays(pairs, st.output_dir / "pairs.jpg");
  }
  const std::size_t paired_count = pairs.size();
  std::vector<cv::Mat> styles;
  for (const auto& p : st.style_sketches) styles.push_back(load_style_sketch(p));
  TrainingData d;
  d.content_count = all.size();
  d.paired_count = paired_count;
  d.train = std::move(train), d.val = std::move(val), d.pairs = std::move(pairs), d.styles = std::move(styles);
  return d;
}

struct CheckpointPaths {
  fs::path state, weights, adam;
};

// The checkpoint (decoder, Adam, step and loss; each file replaced whole) and the exported model
// (model.safetensors with the export styles and meta, kept per step from keep_exports_from);
// returns the model's path.
fs::path save_checkpoint(SketchDecoder& g, torch::optim::Adam& adam, const AdainTrainingSettings& st,
                         const CheckpointPaths& paths, int step, double last_loss, std::map<std::string, std::string> m,
                         const std::vector<std::pair<std::string, Moments>>& export_styles) {
  m["step"] = std::to_string(step);
  write_safetensors(paths.weights.string(), torch_io::module_tensors(*g));
  torch::save(adam, (paths.adam.string() + ".tmp"));
  fs::rename(paths.adam.string() + ".tmp", paths.adam);
  {
    std::ofstream out(paths.state.string() + ".tmp");
    out << nlohmann::json{{"step", step}, {"loss", last_loss}}.dump();
  }
  fs::rename(paths.state.string() + ".tmp", paths.state);
  m["train_loss"] = std::to_string(last_loss);
  const fs::path weights = st.output_dir / "model.safetensors";
  save_adain_model(weights.string(), g, export_styles, m);
  if (st.keep_exports_from > 0 && step >= st.keep_exports_from) {
    char name[32];
    std::snprintf(name, sizeof name, "step-%06d.safetensors", step);
    fs::create_directories(st.output_dir / "exports");
    fs::copy_file(weights, st.output_dir / "exports" / name, fs::copy_options::overwrite_existing);
  }
  return weights;
}

// The loss's fixed validation batch: centre crops of the held-out photos (at most 4), same seed always.
Batch validation_batch(const std::vector<ContentSample>& val, const cv::Mat& style, const AdainTrainingSettings& st) {
  std::mt19937 vr(st.seed + 977);
  const Sampler val_sampler(val, {}, {style}, st);
  return val_sampler.batch(std::min<int>(4, int(val.size()) * 2), vr, st.sparsity);
}

// validation/step_NNNNNN.jpg for the record, validation.jpg as the latest.
void write_validation_grid(const fs::path& dir, int step, const cv::Mat& grid) {
  fs::create_directories(dir / "validation");
  char name[64];
  std::snprintf(name, sizeof name, "step_%06d.jpg", step);
  write_image_file((dir / "validation" / name).string(), grid);
  write_image_file((dir / "validation.jpg").string(), grid);
}

}  // namespace

TrainingOutcome train_adain(const AdainTrainingSettings& st,
                            const std::function<void(const TrainingProgress&)>& progress,
                            const std::function<bool()>& stop_requested) {
  check(st);
  reuse_freed_memory();
  torch::set_num_threads(std::max(1, st.threads));
  auto report = [&](TrainingProgress p) {
    if (progress) progress(p);
  };
  TrainingOutcome outcome;
  fs::create_directories(st.output_dir);
  const fs::path ckpt = st.output_dir / "checkpoint";
  fs::create_directories(ckpt);

  const VggNetwork f = VggNetwork::load(st.encoder.string());
  TrainingData data = prepare_training_data(st, progress, &outcome.skipped_photos);
  const std::vector<ContentSample>& val = data.val;
  const std::vector<cv::Mat>& styles = data.styles;
  const Sampler sampler(std::move(data.train), std::move(data.pairs), styles, st);

  torch::manual_seed(st.seed);
  SketchDecoder g(f.widths());
  torch::optim::Adam adam(g->parameters(), torch::optim::AdamOptions(st.learning_rate));
  const fs::path state_path = ckpt / "state.json", weights_path = ckpt / "decoder.safetensors",
                 adam_path = ckpt / "adam.pt";
  int step = resume_or_init(g, adam, st, state_path, weights_path, adam_path);
  outcome.first_step = step;

  std::vector<std::pair<std::string, Moments>> export_styles;
  for (const auto& s : st.export_styles) export_styles.emplace_back(s.name, style_moments(f, s.sketches, s.name));

  // Fixed validation inputs: the held-out photos whole, and a centre crop batch for the loss.
  const cv::Mat val_style = styles.front();
  const Moments sm = [&] {
    torch::NoGradGuard no_grad;
    return channel_moments(f.relu4_1(torch_io::image_tensor(val_style)));
  }();
  const Batch val_batch = validation_batch(val, val_style, st);
  TrainingLog log(st.output_dir / "loss.csv",
                  {"total", "content", "style", "consistency", "sparsity", "paired", "val_total"}, step);
  const std::map<std::string, std::string> meta = training_meta(st, data.content_count, data.paired_count);

  auto save = [&](double last_loss) {
    report({step, st.steps, last_loss, 0, 0, "checkpoint"});
    outcome.weights =
        save_checkpoint(g, adam, st, {state_path, weights_path, adam_path}, step, last_loss, meta, export_styles);
    log.plot(st.output_dir / "loss.png", "AdaIN sketch decoder, step " + std::to_string(step));
  };

  auto validate = [&]() {
    report({step, st.steps, 0, 0, 0, "validation"});
    torch::NoGradGuard no_grad;
    g->eval();
    const double val_loss = compute_losses(f, g, val_batch, st).total.item<double>();
    const cv::Mat grid = validation_grid(f, g, val, sm, st.validation_photos);
    write_validation_grid(st.output_dir, step, grid);
    g->train();
    return val_loss;
  };

  g->train();
  TrainingPace pace(st.max_minutes, stop_requested);
  LossWindow window;
  double last_loss = 0;
  while (step < st.steps) {
    pace.start_step();
    std::mt19937 rng(st.seed * 7919u + unsigned(step));
    const Batch b = sampler.batch(st.batch, rng, st.sparsity);
    const LossParts p = compute_losses(f, g, b, st);
    adam.zero_grad();
    p.total.backward();
    adam.step();
    ++step;
    last_loss = p.total.item<double>();
    if (!std::isfinite(last_loss))
      throw std::runtime_error("training diverged at step " + std::to_string(step) + " (loss is not finite)");
    window.add({last_loss, p.content.item<double>(), p.style.item<double>(), p.consistency.item<double>(),
                p.sparsity.item<double>(), p.paired.item<double>()});
    pace.end_step();
    const bool validation_due = st.validation_every > 0 && step % st.validation_every == 0;
    if (step % st.log_every == 0 || validation_due || step == st.steps) {
      const double val_loss = validation_due || step == st.steps ? validate() : std::nan("");
      std::vector<double> row = window.take();
      row.push_back(val_loss);
      log.add(step, row);
    }
    report({step, st.steps, last_loss, pace.seconds_per_step(), pace.eta_s(st.steps - step), "train"});
    const bool stopped = pace.should_stop();
    if (step % st.checkpoint_every == 0 || step == st.steps || stopped) save(last_loss);
    if (stopped) break;
  }
  if (outcome.first_step == step && !fs::exists(st.output_dir / "model.safetensors")) save(last_loss);
  outcome.weights = st.output_dir / "model.safetensors";
  outcome.last_step = step;
  outcome.finished = step >= st.steps;
  outcome.last_loss = last_loss;
  return outcome;
}

}  // namespace aisketch
