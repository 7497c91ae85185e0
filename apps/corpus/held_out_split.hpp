// The fixed held-out quarter of the AiSketcher paper's photos (data/splits/aisketcher.json). A photo
// and all of its sketches share one key, "FOLDER/NAME" under corpus/aisketcher: with_preprocessing/a4
// names a4.jpg and a4_final.jpg, three_styles/t4 names t4.jpg and t4_1.jpg … t4_3.jpg. Training drops
// every held-out file; the synthesis benchmark reports on them.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace aisketch {

class HeldOutSplit {
 public:
  // Validated on load: ConfigError names the file and the bad field (held_out[3], say).
  static HeldOutSplit load(const std::filesystem::path& path);
  static HeldOutSplit none() { return {}; }

  // True for a photo or sketch of the AiSketcher corpus whose key is held out.
  bool held_out(const std::filesystem::path& file) const;
  std::size_t size() const { return keys_.size(); }
  const std::filesystem::path& source() const { return source_; }

  // Those of `files` that are not held out, in their order.
  std::vector<std::filesystem::path> training(const std::vector<std::filesystem::path>& files) const;

 private:
  std::set<std::string> keys_;
  std::filesystem::path source_;
};

// "FOLDER/NAME" of a corpus/aisketcher file (the sketch suffixes _final and _k stripped); empty for
// a file outside that corpus's three folders.
std::string aisketcher_key(const std::filesystem::path& file);

// The committed split, DATA/splits/aisketcher.json (data_dir()).
std::filesystem::path default_held_out_split_path();

}  // namespace aisketch
