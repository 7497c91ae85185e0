#include "apps/commands/train_config.hpp"

#include <filesystem>

#include "apps/corpus/corpus_files.hpp"
#include "apps/corpus/held_out_split.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "io/json_fields.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> files_with_suffix(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (e.is_regular_file() && n.size() >= suffix.size() &&
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
        out.push_back(e.path());
    }
  std::sort(out.begin(), out.end());
  return out;
}

fs::path shared_file(const JsonFields& j, const std::string& key, const fs::path& shared) {
  const fs::path p = shared / j.text(key);
  if (!fs::exists(p))
    j.fail(key, std::string("'")
                    .append(p.string())
                    .append("' does not exist (is the shared folder at '")
                    .append(shared.string())
                    .append("'?)"));
  return p;
}

int integer(const JsonFields& j, const std::string& key, int fallback, int min, int max) {
  return int(j.number_or(key, fallback, min, max));
}

// The schedule fields both trainers have, with the settings' own values as the defaults.
template <class Settings>
void read_schedule(const JsonFields& j, Settings& s) {
  s.steps = integer(j, "steps", s.steps, 1, 10000000);
  s.learning_rate = j.number_or("learning_rate", s.learning_rate, 1e-8, 1);
  s.seed = unsigned(integer(j, "seed", int(s.seed), 0, 1 << 30));
  s.log_every = integer(j, "log_every", s.log_every, 1, 1000000);
  s.checkpoint_every = integer(j, "checkpoint_every", s.checkpoint_every, 1, 1000000);
  s.validation_every = integer(j, "validation_every", s.validation_every, 0, 1000000);
  s.threads = integer(j, "threads", s.threads, 1, 256);
}

std::vector<fs::path> content_photos(const nlohmann::json& root, const std::string& key, const fs::path& shared) {
  const JsonFields j(root, "");
  if (!root.contains(key) || !root[key].is_array() || root[key].empty())
    j.fail(key, "must be a non-empty list of corpus names");
  std::vector<fs::path> out;
  for (std::size_t i = 0; i < root[key].size(); ++i) {
    const auto& v = root[key][i];
    const std::string name = v.is_string() ? v.get<std::string>() : "";
    if (name != "aisketcher" && name != "apdrawing" && name != "cufs")
      j.fail(key + "[" + std::to_string(i) + "]", "must be 'aisketcher', 'apdrawing' or 'cufs'");
    const auto photos = corpus_photos(shared.string(), name);
    if (photos.empty())
      j.fail(key + "[" + std::to_string(i) + "]",
             "corpus '" + name + "' has no photos under '" + shared.string() + "'");
    out.insert(out.end(), photos.begin(), photos.end());
  }
  return out;
}

// The AiSketcher photos with the paper's own sketch of them (NAME.jpg beside NAME_final.jpg).
std::vector<std::pair<fs::path, fs::path>> aisketcher_pairs(const fs::path& shared) {
  std::vector<std::pair<fs::path, fs::path>> out;
  for (const fs::path& photo : corpus_photos(shared.string(), "aisketcher")) {
    const fs::path sketch = photo.parent_path() / (photo.stem().string() + "_final.jpg");
    if (fs::exists(sketch)) out.emplace_back(photo, sketch);
  }
  return out;
}

void read_paired(const JsonFields& j, const fs::path& shared, AdainTrainingSettings& s) {
  if (!j.has("paired")) return;
  const JsonFields p = j.object("paired");
  if (p.text_or("corpus", "aisketcher") != "aisketcher")
    p.fail("corpus", "must be 'aisketcher' (the paper's photos with their sketches)");
  s.paired = aisketcher_pairs(shared);
  if (s.paired.empty())
    p.fail("corpus",
           std::string("no AiSketcher photo with a _final sketch under '").append(shared.string()).append("'"));
  s.weights.paired = p.number_or("weight", 10, 0, 1e6);
  s.paired_share = p.number_or("share", s.paired_share, 0, 1);
  s.paired_tolerance_px = int(p.number_or("tolerance_px", s.paired_tolerance_px, 0, 32));
  s.paired_missed_weight = p.number_or("missed_weight", s.paired_missed_weight, 0, 100);
}

// Every held-out photo and sketch leaves every list (data/splits/aisketcher.json unless
// "held_out_split" names another file under the data folder).
void drop_held_out(const JsonFields& j, AdainTrainingSettings& s) {
  const fs::path split_path =
      j.has("held_out_split") ? fs::path(data_dir()) / j.text("held_out_split") : default_held_out_split_path();
  if (!fs::exists(split_path))
    j.fail("held_out_split", std::string("'").append(split_path.string()).append("' does not exist"));
  const HeldOutSplit split = HeldOutSplit::load(split_path);
  s.content_photos = split.training(s.content_photos);
  s.style_sketches = split.training(s.style_sketches);
  for (NamedStyle& ns : s.export_styles) ns.sketches = split.training(ns.sketches);
  std::vector<std::pair<fs::path, fs::path>> pairs;
  for (const auto& pr : s.paired)
    if (!split.held_out(pr.first) && !split.held_out(pr.second)) pairs.push_back(pr);
  s.paired = pairs;
  s.held_out_split = split_path;
}

void read_adain(const nlohmann::json& root, const fs::path& shared, AdainTrainingSettings& s) {
  const JsonFields j(root, "");
  s.encoder = shared_file(j, "encoder", shared);
  s.content_photos = content_photos(root, "content_corpora", shared);
  const JsonFields styles = j.object("style_sketches");
  if (styles.boolean_or("aisketcher", true)) {
    const auto sk = aisketcher_sketches(shared.string());
    if (sk.empty()) styles.fail("aisketcher", "the AiSketcher sketches are not under '" + shared.string() + "'");
    s.style_sketches = sk;
  }
  if (root["style_sketches"].contains("files")) {
    const auto& files = root["style_sketches"]["files"];
    if (!files.is_array()) styles.fail("files", "must be a list of paths under the shared folder");
    for (std::size_t i = 0; i < files.size(); ++i) {
      const fs::path p = shared / (files[i].is_string() ? files[i].get<std::string>() : "");
      if (!files[i].is_string() || !fs::is_regular_file(p))
        styles.fail("files[" + std::to_string(i) + "]", "'" + p.string() + "' is not a file");
      s.style_sketches.push_back(p);
    }
  }
  if (!root.contains("export_styles") || !root["export_styles"].is_array() || root["export_styles"].empty())
    j.fail("export_styles", "must list at least one {name, dir, suffix}");
  for (std::size_t i = 0; i < root["export_styles"].size(); ++i) {
    const JsonFields e(root["export_styles"][i], "export_styles[" + std::to_string(i) + "]");
    NamedStyle ns{e.text("name"), files_with_suffix(shared / e.text("dir"), e.text("suffix"))};
    if (ns.sketches.empty())
      e.fail("suffix", "no file in '" + (shared / e.text("dir")).string() + "' ends with '" + e.text("suffix") + "'");
    s.export_styles.push_back(ns);
  }
  const std::string sparsity = j.text_or("sparsity", "compositional");
  if (sparsity == "none")
    s.sparsity = SparsityKind::none;
  else if (sparsity == "global")
    s.sparsity = SparsityKind::global;
  else if (sparsity == "compositional")
    s.sparsity = SparsityKind::compositional;
  else
    j.fail("sparsity", "must be 'none', 'global' or 'compositional'");
  if (root.contains("loss_weights")) {
    const JsonFields w = j.object("loss_weights");
    s.weights.content = w.number_or("content", 1, 0, 1e6);
    s.weights.style = w.number_or("style", 1, 0, 1e6);
    s.weights.consistency = w.number_or("consistency", 1, 0, 1e6);
    s.weights.sparsity = w.number_or("sparsity", 10, 0, 1e6);
  }
  read_paired(j, shared, s);
  if (j.has("init_decoder")) {
    s.init_decoder = fs::path(data_dir()) / j.text("init_decoder");
    if (!fs::is_regular_file(s.init_decoder))
      j.fail("init_decoder", std::string("'").append(s.init_decoder.string()).append("' is not a file"));
  }
  s.scale = j.number_or("scale", s.scale, 0.25, 4);
  drop_held_out(j, s);
  s.crop = integer(j, "crop", 256, 32, 1024);
  if (s.crop % 8) j.fail("crop", "must be a multiple of 8");
  s.batch = integer(j, "batch", 4, 1, 256);
  read_schedule(j, s);
  s.validation_fraction = j.number_or("validation_fraction", 0.05, 0.001, 0.5);
  s.validation_photos = integer(j, "validation_photos", 4, 1, 64);
  s.keep_exports_from = integer(j, "keep_exports_from", 0, 0, 10000000);
}

void read_brow_config(const nlohmann::json& root, const fs::path& shared, BrowTrainingSettings& s) {
  const JsonFields j(root, "");
  if (!root.contains("pairs") || !root["pairs"].is_array() || root["pairs"].empty())
    j.fail("pairs", "must list folders holding photos/ and sketches/");
  for (std::size_t i = 0; i < root["pairs"].size(); ++i) {
    const std::string key = "pairs[" + std::to_string(i) + "]";
    const auto& v = root["pairs"][i];
    const fs::path dir = shared / (v.is_string() ? v.get<std::string>() : "");
    if (!v.is_string() || !fs::is_directory(dir / "photos") || !fs::is_directory(dir / "sketches"))
      j.fail(key, "'" + dir.string() + "' has no photos/ and sketches/ folders");
    for (const fs::path& photo : files_with_suffix(dir / "photos", ".png")) {
      const fs::path sketch = dir / "sketches" / photo.filename();
      if (fs::exists(sketch)) s.pairs.emplace_back(photo, sketch);
    }
  }
  if (s.pairs.empty()) j.fail("pairs", "no photo has a sketch of the same name");
  s.output_dir = j.text_or("output", "build/train/eyebrow");
  s.patch = integer(j, "patch", 60, 16, 256);
  if (s.patch % 4) j.fail("patch", "must be a multiple of 4");
  s.batch = integer(j, "batch", 16, 1, 512);
  read_schedule(j, s);
  s.base_channels = integer(j, "base_channels", 32, 4, 256);
  s.l1_weight = j.number_or("l1_weight", 100, 0, 1e6);
  s.holdout = j.number_or("holdout", 0.25, 0.01, 0.9);
}

}  // namespace

TrainConfig load_train_config(const std::string& path, const std::string& shared_dir) {
  const nlohmann::json root = read_json_file(path);
  if (!root.is_object()) throw ConfigError("'" + path + "': a training configuration is a JSON object");
  const JsonFields j(root, "");
  TrainConfig c;
  c.model = j.text("model");
  const fs::path shared(shared_dir);
  try {
    if (c.model == "adain") {
      read_adain(root, shared, c.adain);
      c.adain.output_dir = j.text_or("output", "build/train/global");
      c.adain.cache_dir = j.text_or("cache", "build/train/cache");
    } else if (c.model == "eyebrow") {
      read_brow_config(root, shared, c.eyebrow);
    } else {
      j.fail("model", "must be 'adain' or 'eyebrow'");
    }
  } catch (const ConfigError& e) {
    throw ConfigError("'" + path + "': " + e.what());
  }
  return c;
}

}  // namespace aisketch
