// libFuzzer harness: any bytes as a .safetensors weights file (header length, JSON header, dtypes,
// shapes and offsets against the data that follows).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "vision/safetensors_reader.hpp"

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  try {
    (void)aisketch::parse_safetensors(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
