// The exported AdaIN sketch model: the decoder's tensors plus the relu4_1 moments of each named style,
// in one safetensors file with its training facts as metadata (libtorch-only header).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "vision/adain_model_data.hpp"
#include "vision/synthesis/adain.hpp"
#include "vision/synthesis/sketch_decoder.hpp"

namespace aisketch {

struct AdainModelFile {
  SketchDecoder decoder{nullptr};
  std::vector<std::pair<std::string, Moments>> styles;  // 1×C×1×1 each
  std::map<std::string, std::string> metadata;
};

void save_adain_model(const std::string& path, SketchDecoder& decoder,
                      const std::vector<std::pair<std::string, Moments>>& styles,
                      std::map<std::string, std::string> metadata);
// Throws std::runtime_error naming the file and the missing or misshapen tensor.
AdainModelFile load_adain_model(const std::string& path);

}  // namespace aisketch
