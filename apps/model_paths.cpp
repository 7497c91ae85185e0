#include "apps/model_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <vector>

#include "apps/data_paths.hpp"
#include "core/input_error.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

constexpr const char* kEncoderFile = "cd-vgg19-16x/encoder4_distilled.safetensors";

std::string first_existing(const std::vector<std::string>& candidates) {
  for (const auto& c : candidates)
    if (!c.empty() && fs::is_regular_file(c)) return c;
  return {};
}

std::string explicit_or(const std::string& given, const std::string& flag, const std::vector<std::string>& defaults) {
  if (!given.empty()) {
    if (!fs::is_regular_file(given)) throw InputError(flag + " '" + given + "' does not exist");
    return given;
  }
  return first_existing(defaults);
}

}  // namespace

SynthesisWeights find_synthesis_weights(const std::string& encoder, const std::string& model, const std::string& brows) {
  SynthesisWeights w;
  const char* env = std::getenv("AISKETCH_ENCODER");
  const char* home = std::getenv("HOME");
  w.encoder = explicit_or(encoder, "--encoder",
                          {env ? env : "", home ? std::string(home) + "/.cache/aisketch/models/" + kEncoderFile : "", shared_dir() + "/models/" + kEncoderFile});
  w.model = explicit_or(model, "--model", {data_dir() + "/models/adain_sketch.safetensors"});
  w.brows = explicit_or(brows, "--brows", {data_dir() + "/models/eyebrow_pix2pix.safetensors"});
  if (w.encoder.empty()) w.missing = "the AdaIN encoder (" + std::string(kEncoderFile) + ") was not found";
  else if (w.model.empty()) w.missing = "the AdaIN decoder " + data_dir() + "/models/adain_sketch.safetensors was not found";
  return w;
}

void warn_once(const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> said;
  std::lock_guard lock(mutex);
  if (said.insert(message).second) std::cerr << message << std::endl;
}

}  // namespace aisketch
