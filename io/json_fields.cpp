#include "io/json_fields.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace aisketch {

void JsonFields::fail(const std::string& key, const std::string& why) const {
  throw ConfigError("field '" + path_of(key) + "' " + why);
}

const nlohmann::json& JsonFields::at(const std::string& key) const {
  if (!node_.is_object())
    throw ConfigError("'" + (path_.empty() ? std::string("(root)") : path_) + "' must be an object");
  auto it = node_.find(key);
  if (it == node_.end()) fail(key, "is missing");
  return *it;
}

JsonFields JsonFields::object(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_object()) fail(key, "must be an object");
  return JsonFields(v, path_of(key));
}

static std::string range_text(double min, double max) {
  std::ostringstream os;
  os << "[" << min << ", " << max << "]";
  return os.str();
}

double JsonFields::number(const std::string& key, double min, double max) const {
  const auto& v = at(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < min || x > max)
    fail(key, "is " + v.dump() + ", expected a value in " + range_text(min, max));
  return x;
}

double JsonFields::number_or(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? number(key, min, max) : fallback;
}

std::string JsonFields::text(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string JsonFields::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

bool JsonFields::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "must be true or false");
  return v.get<bool>();
}

std::array<double, 2> JsonFields::range(const std::string& key, double min, double max) const {
  auto r = vector<2>(key);
  for (double x : r)
    if (x < min || x > max) fail(key, "has " + std::to_string(x) + ", expected values in " + range_text(min, max));
  if (!(r[0] < r[1])) fail(key, "must be [low, high] with low < high");
  return r;
}

template <std::size_t N>
std::array<double, N> JsonFields::vector(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array() || v.size() != N) fail(key, "must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      fail(key, "must be an array of " + std::to_string(N) + " finite numbers");
    out[i] = v[i].get<double>();
  }
  return out;
}

template std::array<double, 2> JsonFields::vector<2>(const std::string&) const;
template std::array<double, 3> JsonFields::vector<3>(const std::string&) const;

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot read '" + path + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and numbers too large for a double (out_of_range.406)
    throw ConfigError("'" + path + "' is not valid JSON: " + e.what());
  }
}

}  // namespace aisketch
