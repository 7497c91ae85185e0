// libFuzzer harness: any bytes as a training configuration (data/train/*.json), read from a file as
// `aisketch train` reads it, against an empty shared folder; a refusal names the bad field
// (ConfigError), nothing else may escape.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/commands/train_config.hpp"
#include "core/input_error.hpp"
#include "io/json_fields.hpp"

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  // One scratch folder per process, removed when it exits.
  static const struct Scratch {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("aisketch-fuzz-train-" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(path / "shared"); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } scratch;
  const std::filesystem::path& dir = scratch.path;
  const std::string path = (dir / "config.json").string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  try {
    (void)aisketch::load_train_config(path, (dir / "shared").string());
  } catch (const aisketch::ConfigError&) {
  } catch (const aisketch::InputError&) {
  }
  return 0;
}
