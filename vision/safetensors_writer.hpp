// Writes .safetensors files (F32 only), the format the reader takes: what the trainers save their
// weights and checkpoints in.
#pragma once

#include <map>
#include <string>

#include "vision/safetensors_reader.hpp"

namespace aisketch {

std::string serialize_safetensors(const std::map<std::string, TensorData>& tensors,
                                  const std::map<std::string, std::string>& metadata = {});
// Written to PATH.tmp first and renamed, so an interrupted save never leaves a truncated file.
void write_safetensors(const std::string& path, const std::map<std::string, TensorData>& tensors,
                       const std::map<std::string, std::string>& metadata = {});

}  // namespace aisketch
