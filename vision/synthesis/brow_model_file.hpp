// The exported eyebrow generator: its tensors and patch size in one safetensors file (libtorch-only header).
#pragma once

#include <map>
#include <string>

#include "vision/synthesis/brow_networks.hpp"

namespace aisketch {

inline constexpr const char* kBrowModelFormat = "aisketch-brow-unet-1";

struct BrowModelFile {
  BrowGenerator generator{nullptr};
  int patch = 60;
  std::map<std::string, std::string> metadata;
};

void save_brow_model(const std::string& path, BrowGenerator& g, int patch, std::map<std::string, std::string> metadata);
BrowModelFile load_brow_model(const std::string& path);  // throws naming the file and the bad tensor

}  // namespace aisketch
