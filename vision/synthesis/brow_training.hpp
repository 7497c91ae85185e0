// Trains the local eyebrow network (pix2pix: U-Net generator, PatchGAN discriminator, L1 + GAN loss)
// on 60×60 brow patches cut from photo/sketch pairs with the 68 landmarks. Resumable like the
// AdaIN trainer; a quarter of the pairs is held out and scored.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "vision/synthesis/adain_training.hpp"

namespace aisketch {

struct BrowTrainingSettings {
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> pairs;  // photo, artist's sketch
  std::filesystem::path output_dir = "build/train/eyebrow";
  int patch = 60, batch = 16, steps = 3000, base_channels = 32;
  double learning_rate = 2e-4, l1_weight = 100;
  unsigned seed = 1;
  int threads = 2, log_every = 10, checkpoint_every = 200, validation_every = 500;
  double holdout = 0.25;
  double max_minutes = 0;
};

struct BrowTrainingOutcome {
  int first_step = 0, last_step = 0, train_patches = 0, held_out_patches = 0;
  bool finished = false;
  double held_out_l1 = 0, held_out_f = 0;  // generator vs the binarized sketch on held-out patches
  std::filesystem::path weights;
  std::vector<std::string> skipped;
};

BrowTrainingOutcome train_brows(const BrowTrainingSettings& settings,
                                const std::function<void(const TrainingProgress&)>& progress = {},
                                const std::function<bool()>& stop_requested = {});

}  // namespace aisketch
