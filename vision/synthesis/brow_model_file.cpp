#include "vision/synthesis/brow_model_file.hpp"

#include <stdexcept>

#include "core/input_error.hpp"
#include "vision/safetensors_writer.hpp"
#include "vision/synthesis/torch_tensors.hpp"

namespace aisketch {

void save_brow_model(const std::string& path, BrowGenerator& g, int patch,
                     std::map<std::string, std::string> metadata) {
  metadata["format"] = kBrowModelFormat;
  metadata["patch"] = std::to_string(patch);
  metadata["base_channels"] = std::to_string(g->base_channels());
  write_safetensors(path, torch_io::module_tensors(*g), metadata);
}

BrowModelFile load_brow_model(const std::string& path) {
  const SafetensorsFile f = read_safetensors(path);
  const std::string what = "'" + path + "'";
  auto get = [&](const std::string& key) {
    auto it = f.metadata.find(key);
    if (it == f.metadata.end())
      throw InputError(what + " is not an AiSketch eyebrow model (metadata '" + key + "' is missing)");
    return it->second;
  };
  if (get("format") != kBrowModelFormat) throw InputError(what + " is not an AiSketch eyebrow model");
  BrowModelFile m;
  try {
    m.patch = std::stoi(get("patch"));
    const int c = std::stoi(get("base_channels"));
    if (c < 1 || c > 1024 || m.patch < 16 || m.patch > 512) throw std::invalid_argument("range");
    m.generator = BrowGenerator(c);
  } catch (const std::logic_error&) {
    throw InputError(what + ": metadata 'patch' or 'base_channels' is not a sensible number");
  }
  torch_io::load_module_tensors(*m.generator, f, what);
  m.generator->eval();
  m.metadata = f.metadata;
  return m;
}

}  // namespace aisketch
