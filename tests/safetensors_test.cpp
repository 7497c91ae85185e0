// The safetensors reader on files the test writes itself: values and shapes round-trip, half floats
// convert, and corrupt headers or offsets are errors rather than crashes; the writer's files read back.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>

#include <nlohmann/json.hpp>

#include "vision/safetensors_reader.hpp"
#include "vision/safetensors_writer.hpp"

namespace aisketch {
namespace {

std::string make_file(const nlohmann::json& header, const std::string& data) {
  const std::string h = header.dump();
  std::string out(8, '\0');
  uint64_t n = h.size();
  for (int i = 0; i < 8; ++i) out[std::size_t(i)] = char((n >> (8 * i)) & 0xFF);
  return out + h + data;
}

std::string floats(const std::vector<float>& v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), v.data(), s.size());
  return s;
}

TEST(Safetensors, RoundTripsF32AndConvertsHalfFloats) {
  std::vector<float> a{1.5f, -2.0f, 3.25f, 0.0f, 7.0f, -0.5f};
  std::string data = floats(a);
  const uint16_t halves[] = {0x3C00, 0xC000, 0x3555, 0x0001};  // 1, -2, ~0.3333, smallest subnormal
  std::string h(8, '\0');
  std::memcpy(h.data(), halves, 8);
  const uint16_t bf[] = {0x3F80, 0x4049};  // 1.0, ~3.14
  std::string b(4, '\0');
  std::memcpy(b.data(), bf, 4);
  nlohmann::json header = {{"w", {{"dtype", "F32"}, {"shape", {2, 3}}, {"data_offsets", {0, 24}}}},
                           {"h", {{"dtype", "F16"}, {"shape", {4}}, {"data_offsets", {24, 32}}}},
                           {"b", {{"dtype", "BF16"}, {"shape", {2}}, {"data_offsets", {32, 36}}}},
                           {"__metadata__", {{"source", "test"}}}};
  const SafetensorsFile f = parse_safetensors(make_file(header, data + h + b));
  EXPECT_EQ(f.at("w").shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(f.at("w").values, a);
  EXPECT_FLOAT_EQ(f.at("h").values[0], 1.0f);
  EXPECT_FLOAT_EQ(f.at("h").values[1], -2.0f);
  EXPECT_NEAR(f.at("h").values[2], 1.0 / 3.0, 1e-3);
  EXPECT_FLOAT_EQ(f.at("h").values[3], 5.960464477539063e-08f);
  EXPECT_FLOAT_EQ(f.at("b").values[0], 1.0f);
  EXPECT_NEAR(f.at("b").values[1], 3.14, 0.01);
  EXPECT_EQ(f.metadata.at("source"), "test");
  EXPECT_THROW(f.at("missing"), std::runtime_error);
}

TEST(Safetensors, CorruptFilesAreErrors) {
  const std::string data = floats({1, 2, 3, 4});
  auto header = [](nlohmann::json offsets, std::string dtype = "F32", nlohmann::json shape = {4}) {
    return nlohmann::json{{"t", {{"dtype", dtype}, {"shape", shape}, {"data_offsets", offsets}}}};
  };
  EXPECT_THROW(parse_safetensors("abc"), std::runtime_error);
  EXPECT_THROW(parse_safetensors(make_file(header({0, 20}), data)), std::runtime_error);  // past the end
  EXPECT_THROW(parse_safetensors(make_file(header({0, 12}), data)), std::runtime_error);  // size mismatch
  EXPECT_THROW(parse_safetensors(make_file(header({8, 4}), data)), std::runtime_error);   // reversed
  EXPECT_THROW(parse_safetensors(make_file(header({0, 16}, "I64"), data)), std::runtime_error);
  EXPECT_THROW(parse_safetensors(make_file(header({0, 16}, "F32", {-4}), data)), std::runtime_error);
  std::string bad = make_file(header({0, 16}), data);
  bad[0] = char(0xFF);  // header length far beyond the file
  EXPECT_THROW(parse_safetensors(bad), std::runtime_error);
  std::string truncated = make_file(header({0, 16}), data);
  EXPECT_THROW(parse_safetensors(truncated.substr(0, 20)), std::runtime_error);
  // Random garbage never crashes.
  std::mt19937 rng(5);
  for (int i = 0; i < 500; ++i) {
    std::string junk = make_file(header({0, 16}), data);
    for (int k = 0; k < 4; ++k) junk[std::uniform_int_distribution<std::size_t>(0, junk.size() - 1)(rng)] = char(rng());
    try {
      parse_safetensors(junk);
    } catch (const std::exception&) {
    }
  }
}

TEST(SafetensorsWriter, RandomTensorsRoundTripAndEveryTruncationIsAnError) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    std::map<std::string, TensorData> tensors;
    const int count = 1 + int(rng() % 5);
    for (int k = 0; k < count; ++k) {
      TensorData t;
      const int dims = int(rng() % 4);
      for (int d = 0; d < dims; ++d) t.shape.push_back(int64_t(1 + rng() % 6));
      t.values.resize(std::size_t(t.numel()));
      for (float& v : t.values) v = std::uniform_real_distribution<float>(-5, 5)(rng);
      tensors["layer" + std::to_string(k) + ".weight"] = t;
    }
    const std::string bytes = serialize_safetensors(tensors, {{"step", std::to_string(trial)}});
    const SafetensorsFile back = parse_safetensors(bytes);
    EXPECT_EQ(back.metadata.at("step"), std::to_string(trial));
    ASSERT_EQ(back.tensors.size(), tensors.size());
    for (const auto& [name, t] : tensors) {
      EXPECT_EQ(back.at(name).shape, t.shape);
      EXPECT_EQ(back.at(name).values, t.values);
    }
    for (std::size_t cut = 0; cut < bytes.size(); cut += 1 + bytes.size() / 37)
      EXPECT_THROW(parse_safetensors(bytes.substr(0, cut)), std::runtime_error) << "cut at " << cut;
  }
  TensorData wrong{{2, 3}, {1, 2, 3}};
  EXPECT_THROW(serialize_safetensors({{"x", wrong}}), std::invalid_argument);
}

}  // namespace
}  // namespace aisketch
