// libFuzzer harness: any bytes as an uploaded photo, through the header sniffer and the decoder
// path the station and `draw` use (format check, size limit, EXIF orientation).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/input_error.hpp"
#include "io/image_file.hpp"

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)aisketch::sniff_image_header(bytes);
    (void)aisketch::decode_image_bytes(bytes, "fuzz", {4.0, true});
  } catch (const aisketch::InputError&) {
  }
  return 0;
}
