#include "vision/synthesis/adain_model_file.hpp"

#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "vision/safetensors_writer.hpp"
#include "vision/synthesis/torch_tensors.hpp"

namespace aisketch {

void save_adain_model(const std::string& path, SketchDecoder& decoder,
                      const std::vector<std::pair<std::string, Moments>>& styles,
                      std::map<std::string, std::string> metadata) {
  std::map<std::string, TensorData> tensors = torch_io::module_tensors(*decoder);
  std::string names;
  for (const auto& [name, m] : styles) {
    if (name.empty() || name.find(',') != std::string::npos)
      throw std::invalid_argument("style names must be non-empty and without commas");
    tensors["style." + name + ".mean"] = torch_io::to_data(m.mean.flatten());
    tensors["style." + name + ".std"] = torch_io::to_data(m.stddev.flatten());
    names += (names.empty() ? "" : ",") + name;
  }
  metadata["format"] = kAdainModelFormat;
  metadata["styles"] = names;
  write_safetensors(path, tensors, metadata);
}

AdainModelFile load_adain_model(const std::string& path) {
  const SafetensorsFile f = read_safetensors(path);
  const std::string what = "'" + path + "'";
  auto fmt = f.metadata.find("format");
  if (fmt == f.metadata.end() || fmt->second != kAdainModelFormat)
    throw InputError(what + " is not an AiSketch AdaIN model (metadata 'format' is not " + kAdainModelFormat + ")");
  AdainModelFile m;
  m.metadata = f.metadata;
  m.decoder = SketchDecoder(decoder_widths(f, what));
  torch_io::load_module_tensors(*m.decoder, f, what);
  m.decoder->eval();
  std::stringstream names(f.metadata.count("styles") ? f.metadata.at("styles") : "");
  const int channels = m.decoder->widths()[3];
  for (std::string name; std::getline(names, name, ',');) {
    Moments s;
    for (const char* part : {"mean", "std"}) {
      const std::string key = "style." + name + "." + part;
      if (!f.tensors.count(key)) throw InputError(what + ": tensor '" + key + "' is missing");
      const TensorData& t = f.at(key);
      if (t.numel() != channels)
        throw InputError(what + ": tensor '" + key + "' has " + std::to_string(t.numel()) +
                         " values, the decoder needs " + std::to_string(channels));
      (std::string(part) == "mean" ? s.mean : s.stddev) = torch_io::to_tensor(t).view({1, channels, 1, 1});
    }
    m.styles.emplace_back(name, s);
  }
  if (m.styles.empty()) throw InputError(what + " carries no styles");
  return m;
}

}  // namespace aisketch
