#include "apps/pipeline/model_paths.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <vector>

#include <openssl/evp.h>

#include "apps/pipeline/data_paths.hpp"
#include "core/input_error.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

constexpr const char* kEncoderFile = "cd-vgg19-16x/encoder4_distilled.safetensors";
// The committed encoder's SHA-256 (data/models/README.md); any copy found on the default paths must match.
constexpr const char* kEncoderSha256 = "1fd09a1ab9b757c7d90c2ba8678e7963e6d225bca62da0099a8181a62494b0b1";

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

std::string person_segmentation_model_path() {
  return data_dir() + "/models/mediapipe-selfie-segmentation/selfie_segmentation.tflite";
}

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  if (!ctx || EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr) != 1) throw std::runtime_error("SHA-256 is not available");
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) EVP_DigestUpdate(ctx, buf, std::size_t(in.gcount()));
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_DigestFinal_ex(ctx, md, &len);
  EVP_MD_CTX_free(ctx);
  std::string hex;
  char two[3];
  for (unsigned int i = 0; i < len; ++i) std::snprintf(two, sizeof two, "%02x", md[i]), hex += two;
  return hex;
}

SynthesisWeights find_synthesis_weights(const std::string& encoder, const std::string& model,
                                        const std::string& brows) {
  SynthesisWeights w;
  const char* env = std::getenv("AISKETCH_ENCODER");
  const char* home = std::getenv("HOME");
  w.encoder = explicit_or(encoder, "--encoder",
                          {env ? env : "", data_dir() + "/models/" + kEncoderFile,
                           home ? std::string(home) + "/.cache/aisketch/models/" + kEncoderFile : "",
                           shared_dir() + "/models/" + kEncoderFile});
  if (encoder.empty() && !w.encoder.empty() && fs::path(w.encoder).filename() == fs::path(kEncoderFile).filename()) {
    // Checked on load: a damaged or different file under the encoder's name is refused, never half-used.
    const std::string got = file_sha256(w.encoder);
    if (got != kEncoderSha256)
      throw InputError("the AdaIN encoder '" + w.encoder + "' has SHA-256 " + got + ", not the expected " +
                       kEncoderSha256 + " (data/models/README.md)");
  }
  w.model = explicit_or(model, "--model", {data_dir() + "/models/adain_sketch.safetensors"});
  w.brows = explicit_or(brows, "--brows", {data_dir() + "/models/eyebrow_pix2pix.safetensors"});
  if (w.encoder.empty())
    w.missing = "the AdaIN encoder (" + std::string(kEncoderFile) + ") was not found";
  else if (w.model.empty())
    w.missing = "the AdaIN decoder " + data_dir() + "/models/adain_sketch.safetensors was not found";
  return w;
}

void warn_once(const std::string& message) {
  static std::mutex mutex;
  static std::set<std::string> said;
  std::lock_guard lock(mutex);
  if (said.insert(message).second) std::cerr << message << std::endl;
}

}  // namespace aisketch
