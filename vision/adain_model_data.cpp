#include "vision/adain_model_data.hpp"

#include <sstream>

#include "core/input_error.hpp"

namespace aisketch {

std::array<int, 4> decoder_widths(const SafetensorsFile& f, const std::string& what) {
  auto in_channels = [&](const std::string& layer) {
    const std::string name = layer + ".weight";
    if (!f.tensors.count(name)) throw InputError(what + ": decoder tensor '" + name + "' is missing");
    const TensorData& t = f.at(name);
    if (t.shape.size() != 4) throw InputError(what + ": decoder tensor '" + name + "' is not a convolution kernel");
    return int(t.shape[1]);
  };
  return {in_channels("conv12"), in_channels("conv22"), in_channels("conv32"), in_channels("conv41")};
}

AdainModelData read_adain_model(const std::string& path) {
  AdainModelData m;
  m.file = read_safetensors(path);
  const std::string what = "'" + path + "'";
  auto fmt = m.file.metadata.find("format");
  if (fmt == m.file.metadata.end() || fmt->second != kAdainModelFormat)
    throw InputError(what + " is not an AiSketch AdaIN model (metadata 'format' is not " + kAdainModelFormat + ")");
  m.metadata = m.file.metadata;
  m.widths = decoder_widths(m.file, what);
  std::stringstream names(m.metadata.count("styles") ? m.metadata.at("styles") : "");
  const auto channels = std::size_t(m.widths[3]);
  for (std::string name; std::getline(names, name, ',');) {
    StyleMoments s;
    for (const char* part : {"mean", "std"}) {
      const std::string key = "style." + name + "." + part;
      if (!m.file.tensors.count(key)) throw InputError(what + ": tensor '" + key + "' is missing");
      const TensorData& t = m.file.at(key);
      if (std::size_t(t.numel()) != channels)
        throw InputError(what + ": tensor '" + key + "' has " + std::to_string(t.numel()) +
                         " values, the decoder needs " + std::to_string(channels));
      (std::string(part) == "mean" ? s.mean : s.stddev) = t.values;
    }
    m.styles.emplace_back(name, std::move(s));
  }
  if (m.styles.empty()) throw InputError(what + " carries no styles");
  return m;
}

}  // namespace aisketch
