// Reads .safetensors weight files (8-byte header length, JSON header, raw little-endian data), checking
// every offset and size against the file so a corrupt file is an error, never a crash.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace aisketch {

struct TensorData {
  std::vector<int64_t> shape;
  std::vector<float> values;  // F32, F16 and BF16 are all converted to float
  int64_t numel() const {
    int64_t n = 1;
    for (int64_t d : shape) n *= d;
    return n;
  }
};

struct SafetensorsFile {
  std::map<std::string, TensorData> tensors;
  std::map<std::string, std::string> metadata;

  const TensorData& at(const std::string& name) const;  // throws naming the missing tensor
};

// Throws std::runtime_error naming the file and the problem.
SafetensorsFile read_safetensors(const std::string& path);
SafetensorsFile parse_safetensors(const std::string& bytes);

}  // namespace aisketch
