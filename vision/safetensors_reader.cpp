#include "vision/safetensors_reader.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"

namespace aisketch {

namespace {

float half_to_float(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000) << 16, exp = (h >> 10) & 0x1F, mant = h & 0x3FF;
  uint32_t bits;
  if (exp == 0) {
    if (mant == 0)
      bits = sign;
    else {  // subnormal: renormalize
      int e = -1;
      uint32_t m = mant;
      do {
        m <<= 1;
        ++e;
      } while (!(m & 0x400));
      bits = sign | uint32_t(127 - 15 - e) << 23 | (m & 0x3FF) << 13;
    }
  } else if (exp == 31) {
    bits = sign | 0x7F800000u | mant << 13;
  } else {
    bits = sign | (exp + 127 - 15) << 23 | mant << 13;
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

const TensorData& SafetensorsFile::at(const std::string& name) const {
  auto it = tensors.find(name);
  if (it == tensors.end()) throw InputError("tensor '" + name + "' is missing from the weights");
  return it->second;
}

namespace {

SafetensorsFile parse_checked(const std::string& bytes) {
  if (bytes.size() < 8) throw InputError("too short for a safetensors header");
  uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | uint8_t(bytes[std::size_t(i)]);
  if (n > bytes.size() - 8 || n > (100u << 20))
    throw InputError("header length " + std::to_string(n) + " exceeds the file");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.substr(8, n));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(std::string("header is not JSON: ") + e.what());
  }
  if (!header.is_object()) throw InputError("header is not a JSON object");
  const std::size_t base = 8 + std::size_t(n), data_size = bytes.size() - base;
  SafetensorsFile out;
  for (const auto& [name, info] : header.items()) {
    if (name == "__metadata__") {
      if (info.is_object())
        for (const auto& [k, v] : info.items()) out.metadata[k] = v.is_string() ? v.get<std::string>() : v.dump();
      continue;
    }
    if (!info.is_object() || !info.contains("dtype") || !info.contains("shape") || !info.contains("data_offsets"))
      throw InputError("tensor '" + name + "' lacks dtype, shape or data_offsets");
    const std::string dtype = info["dtype"].get<std::string>();
    TensorData t;
    uint64_t count = 1;
    for (const auto& d : info["shape"]) {
      if (!d.is_number_integer() || d.get<int64_t>() < 0) throw InputError("tensor '" + name + "' has a bad shape");
      t.shape.push_back(d.get<int64_t>());
      count *= uint64_t(t.shape.back());
      if (count > data_size) throw InputError("tensor '" + name + "' is larger than the file");
    }
    const auto& off = info["data_offsets"];
    if (!off.is_array() || off.size() != 2) throw InputError("tensor '" + name + "' has bad data_offsets");
    const uint64_t begin = off[0].get<uint64_t>(), end = off[1].get<uint64_t>();
    const std::size_t elem = dtype == "F32" ? 4 : (dtype == "F16" || dtype == "BF16") ? 2 : 0;
    if (elem == 0) throw InputError("tensor '" + name + "' has unsupported dtype " + dtype);
    if (begin > end || end > data_size || (end - begin) != count * elem)
      throw InputError("tensor '" + name + "' data does not match its shape or lies outside the file");
    t.values.resize(std::size_t(t.numel()));
    const char* p = bytes.data() + base + begin;
    for (std::size_t i = 0; i < t.values.size(); ++i) {
      if (elem == 4) {
        std::memcpy(&t.values[i], p + 4 * i, 4);
      } else {
        uint16_t h;
        std::memcpy(&h, p + 2 * i, 2);
        if (dtype == "F16")
          t.values[i] = half_to_float(h);
        else {
          const uint32_t bits = uint32_t(h) << 16;
          std::memcpy(&t.values[i], &bits, 4);
        }
      }
    }
    out.tensors.emplace(name, std::move(t));
  }
  return out;
}

}  // namespace

SafetensorsFile parse_safetensors(const std::string& bytes) {
  try {
    return parse_checked(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("malformed header: ") + e.what());
  }
}

SafetensorsFile read_safetensors(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read weights '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    return parse_safetensors(ss.str());
  } catch (const std::runtime_error& e) {
    throw InputError("'" + path + "': " + e.what());
  }
}

}  // namespace aisketch
