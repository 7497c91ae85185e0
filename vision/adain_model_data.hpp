// The AdaIN sketch model file read without libtorch: the decoder's tensors, the encoder widths they were
// trained for, and each named style's relu4_1 moments (per channel, in the encoder's feature units).
// Both runtimes of the network read it through here, so that a bad file gets the same message from either.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vision/safetensors_reader.hpp"

namespace aisketch {

inline constexpr const char* kAdainModelFormat = "aisketch-adain-sketch-1";

struct StyleMoments {
  std::vector<float> mean, stddev;  // one per relu4_1 channel
};

struct AdainModelData {
  SafetensorsFile file;         // the decoder's tensors (conv41 … conv11 .weight/.bias) among them
  std::array<int, 4> widths{};  // the encoder's channels at relu1_1 … relu4_1 the decoder mirrors
  std::vector<std::pair<std::string, StyleMoments>> styles;
  std::map<std::string, std::string> metadata;
};

// Widths read back from a decoder's tensors (conv12 and the inputs of conv22, conv32, conv41).
// Throws InputError naming `what` and the missing tensor.
std::array<int, 4> decoder_widths(const SafetensorsFile& f, const std::string& what);

// Throws std::runtime_error (unreadable file) or InputError (not an AdaIN model, no styles, a style of
// the wrong length), naming the file and the tensor.
AdainModelData read_adain_model(const std::string& path);

}  // namespace aisketch
