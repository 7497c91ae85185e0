// Trains the AdaIN sketch decoder g against the fixed encoder f: content, style, self-consistency and
// (compositional or global) sparsity losses, Adam; optionally a paired term toward artists' sketches of
// some of the photos (synthesis_losses.hpp: paired_loss). Resumable: decoder, optimizer and step are saved
// every checkpoint_every steps and picked up again from output_dir; batches depend only on the seed
// and the step, so a resumed run sees the same data it would have seen.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace aisketch {

enum class SparsityKind { none, global, compositional };

struct SynthesisLossWeights {
  double content = 1.0, style = 1.0, consistency = 1.0, sparsity = 10.0;
  double paired = 0.0;  // off unless pairs are given
};

// A style the exported model carries: the relu4_1 moments averaged over some sketches.
struct NamedStyle {
  std::string name;
  std::vector<std::filesystem::path> sketches;
};

struct AdainTrainingSettings {
  std::filesystem::path encoder;
  std::vector<std::filesystem::path> content_photos, style_sketches;
  // (photo, the artist's sketch of it framed as the photo) for the paired term.
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> paired;
  double paired_share = 0.5;          // of each batch's crops, on average, drawn from the pairs
  int paired_tolerance_px = 3;        // at the training scale
  double paired_missed_weight = 1.0;  // the paired term's missed-line share against its stray-ink share
  std::vector<NamedStyle> export_styles;
  std::filesystem::path output_dir, cache_dir;
  std::filesystem::path init_decoder;    // a model file whose decoder a fresh run starts from (empty: random, seed)
  std::filesystem::path held_out_split;  // recorded in the model's metadata; the lists above are already without it
  SynthesisLossWeights weights;
  SparsityKind sparsity = SparsityKind::compositional;
  int crop = 256, batch = 4, steps = 20000;
  double scale =
      1.0;  // photos (and targets) enlarged by this before cropping: the pipeline synthesizes at --synth-scale
  double learning_rate = 1e-4;
  unsigned seed = 1;
  int threads = 2;
  int log_every = 10, checkpoint_every = 200, validation_every = 1000, validation_photos = 4;
  double validation_fraction = 0.05;
  double max_minutes = 0;  // stop (after a checkpoint) once this much wall time has passed; 0: no limit
  // Each checkpoint's model file is also kept as exports/step-NNNNNN.safetensors from this step on
  // (for averaging the late exports); 0: only model.safetensors, overwritten.
  int keep_exports_from = 0;
};

struct TrainingProgress {
  int step = 0, steps = 0;
  double loss = 0, seconds_per_step = 0, eta_s = 0;
  std::string phase;  // "data", "pairs", "train", "checkpoint", "validation"
};

struct TrainingOutcome {
  int first_step = 0, last_step = 0;
  bool finished = false;  // reached `steps`
  double last_loss = 0;
  std::filesystem::path weights;  // the exported model
  std::vector<std::string> skipped_photos;
};

TrainingOutcome train_adain(const AdainTrainingSettings& settings,
                            const std::function<void(const TrainingProgress&)>& progress = {},
                            const std::function<bool()>& stop_requested = {});

}  // namespace aisketch
