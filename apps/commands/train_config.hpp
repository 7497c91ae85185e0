// Reads a training configuration (data/train/*.json) into the trainer's settings, resolving corpus
// names and files against the shared folder. Every bad field is a ConfigError naming it.
#pragma once

#include <string>

#include "vision/synthesis/adain_training.hpp"
#include "vision/synthesis/brow_training.hpp"

namespace aisketch {

struct TrainConfig {
  std::string model;  // "adain" or "eyebrow"
  AdainTrainingSettings adain;
  BrowTrainingSettings eyebrow;
};

TrainConfig load_train_config(const std::string& path, const std::string& shared_dir);

}  // namespace aisketch
