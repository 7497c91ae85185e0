#include "apps/corpus/held_out_split.hpp"

#include <algorithm>

#include "apps/pipeline/data_paths.hpp"
#include "io/json_fields.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFolders[] = {"with_preprocessing", "without_preprocessing", "three_styles"};

bool known_folder(const std::string& f) {
  return std::find(std::begin(kFolders), std::end(kFolders), f) != std::end(kFolders);
}

// a4_final → a4, t11_2 → t11
std::string photo_stem(const std::string& stem) {
  const auto cut = stem.find('_');
  return cut == std::string::npos ? stem : stem.substr(0, cut);
}

}  // namespace

std::string aisketcher_key(const fs::path& file) {
  const std::string folder = file.parent_path().filename().string();
  if (!known_folder(folder)) return {};
  return folder + "/" + photo_stem(file.stem().string());
}

HeldOutSplit HeldOutSplit::load(const fs::path& path) {
  const nlohmann::json root = read_json_file(path.string());
  const std::string where = std::string("'").append(path.string()).append("': ");
  if (!root.is_object()) throw ConfigError(where + "a split is a JSON object with a held_out list");
  const JsonFields j(root, "");
  HeldOutSplit s;
  s.source_ = path;
  try {
    if (!root.contains("held_out") || !root["held_out"].is_array() || root["held_out"].empty())
      j.fail("held_out", "must be a non-empty list of \"FOLDER/NAME\" keys");
    for (std::size_t i = 0; i < root["held_out"].size(); ++i) {
      const auto& v = root["held_out"][i];
      const std::string key = v.is_string() ? v.get<std::string>() : "";
      const auto slash = key.find('/');
      const std::string field = "held_out[" + std::to_string(i) + "]";
      if (slash == std::string::npos || !known_folder(key.substr(0, slash)) || slash + 1 >= key.size() ||
          key.find_first_of("/_.", slash + 1) != std::string::npos)
        j.fail(field,
               "must be \"with_preprocessing/NAME\", \"without_preprocessing/NAME\" or \"three_styles/NAME\" with a "
               "bare photo name");
      if (!s.keys_.insert(key).second) j.fail(field, std::string("'").append(key).append("' is listed twice"));
    }
  } catch (const ConfigError& e) {
    throw ConfigError(where + e.what());
  }
  return s;
}

bool HeldOutSplit::held_out(const fs::path& file) const {
  const std::string key = aisketcher_key(file);
  return !key.empty() && keys_.count(key) > 0;
}

std::vector<fs::path> HeldOutSplit::training(const std::vector<fs::path>& files) const {
  std::vector<fs::path> out;
  for (const fs::path& f : files)
    if (!held_out(f)) out.push_back(f);
  return out;
}

fs::path default_held_out_split_path() { return fs::path(data_dir()) / "splits" / "aisketcher.json"; }

}  // namespace aisketch
