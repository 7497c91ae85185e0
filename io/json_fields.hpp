// Reads typed fields from JSON configuration; every failure names the dotted path of the bad field.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace aisketch {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class JsonFields {
 public:
  JsonFields(const nlohmann::json& node, std::string path) : node_(node), path_(std::move(path)) {}

  JsonFields object(const std::string& key) const;
  double number(const std::string& key, double min, double max) const;
  double number_or(const std::string& key, double fallback, double min, double max) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // A [low, high] pair with low < high, both within [min, max].
  std::array<double, 2> range(const std::string& key, double min, double max) const;
  template <std::size_t N>
  std::array<double, N> vector(const std::string& key) const;
  bool has(const std::string& key) const { return node_.contains(key); }
  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

 private:
  const nlohmann::json& at(const std::string& key) const;
  const nlohmann::json& node_;
  std::string path_;
};

// Parses a JSON file; a missing or malformed file is a ConfigError naming the file.
nlohmann::json read_json_file(const std::string& path);

}  // namespace aisketch
