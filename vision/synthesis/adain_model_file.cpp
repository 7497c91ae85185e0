#include "vision/synthesis/adain_model_file.hpp"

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
  const AdainModelData data = read_adain_model(path);
  AdainModelFile m;
  m.metadata = data.metadata;
  m.decoder = SketchDecoder(data.widths);
  torch_io::load_module_tensors(*m.decoder, data.file, "'" + path + "'");
  m.decoder->eval();
  const int64_t channels = data.widths[3];
  for (const auto& [name, s] : data.styles) {
    TensorData mean{{channels}, s.mean}, sd{{channels}, s.stddev};
    m.styles.emplace_back(name, Moments{torch_io::to_tensor(mean).view({1, channels, 1, 1}),
                                        torch_io::to_tensor(sd).view({1, channels, 1, 1})});
  }
  return m;
}

}  // namespace aisketch
