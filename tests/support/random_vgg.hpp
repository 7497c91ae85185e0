// Writes a VGG encoder safetensors file with random weights and the layer names of the real one, so
// synthesis tests run without ../shared.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aisketch::testing {

// Writes a safetensors file with VGG layer names and the given widths, random weights.
inline std::string write_random_vgg(const std::filesystem::path& path, const std::array<int, 4>& w,
                                    bool break_chain = false) {
  struct Layer {
    std::string name;
    int in, out, k;
  };
  std::vector<Layer> layers = {{"conv0", 3, 3, 1},        {"conv11", 3, w[0], 3},
                               {"conv12", w[0], w[0], 3}, {"conv21", w[0], w[1], 3},
                               {"conv22", w[1], w[1], 3}, {"conv31", w[1], w[2], 3},
                               {"conv32", w[2], w[2], 3}, {"conv33", w[2], w[2], 3},
                               {"conv34", w[2], w[2], 3}, {"conv41", break_chain ? w[2] + 1 : w[2], w[3], 3}};
  nlohmann::json header;
  std::string data;
  std::mt19937 rng(3);
  auto add = [&](const std::string& name, std::vector<int64_t> shape, float scale) {
    std::size_t n = 1;
    for (auto d : shape) n *= std::size_t(d);
    std::vector<float> v(n);
    std::normal_distribution<float> g(0, scale);
    for (auto& x : v) x = g(rng);
    header[name] = {{"dtype", "F32"}, {"shape", shape}, {"data_offsets", {data.size(), data.size() + 4 * n}}};
    data.append(reinterpret_cast<const char*>(v.data()), 4 * n);
  };
  for (const auto& l : layers) {
    add(l.name + ".weight", {l.out, l.in, l.k, l.k}, std::sqrt(2.0f / float(l.in * l.k * l.k)));
    add(l.name + ".bias", {l.out}, 0.01f);
  }
  const std::string h = header.dump();
  std::ofstream out(path, std::ios::binary);
  uint64_t n = h.size();
  out.write(reinterpret_cast<const char*>(&n), 8);
  out << h << data;
  return path.string();
}

}  // namespace aisketch::testing
