#include "apps/pipeline/pen_catalog.hpp"

#include <algorithm>
#include <set>

#include "apps/pipeline/data_paths.hpp"
#include "core/input_error.hpp"
#include "io/json_fields.hpp"

namespace aisketch {

std::string pen_catalog_path() { return data_dir() + "/pens.json"; }

std::vector<NamedPen> load_pen_catalog(const std::string& path) {
  const nlohmann::json j = read_json_file(path);
  const auto fail = [&](const std::string& field, const std::string& why) -> void {
    throw ConfigError(path + ": " + field + ": " + why);
  };
  if (!j.is_object() || !j.contains("pens")) fail("pens", "missing (an array of {name, width_mm, description})");
  const nlohmann::json& list = j.at("pens");
  if (!list.is_array() || list.empty()) fail("pens", "must be a non-empty array");
  std::vector<NamedPen> pens;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "pens[" + std::to_string(i) + "]";
    if (!list[i].is_object()) fail(at, "must be an object");
    const JsonFields f(list[i], at);
    NamedPen pen;
    try {
      pen.name = f.text("name");
      pen.width_mm = f.number("width_mm", 0.2, 5.0);
      pen.description = f.text_or("description", "");
    } catch (const ConfigError& e) {
      throw ConfigError(path + ": " + e.what());
    }
    const bool well_formed = !pen.name.empty() && std::all_of(pen.name.begin(), pen.name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    });
    if (!well_formed) fail(at + ".name", "'" + pen.name + "' must be lower-case letters, digits and '-'");
    if (!seen.insert(pen.name).second) fail(at + ".name", "'" + pen.name + "' is named twice");
    pens.push_back(pen);
  }
  return pens;
}

const NamedPen& find_pen(const std::vector<NamedPen>& pens, const std::string& name) {
  for (const NamedPen& p : pens)
    if (p.name == name) return p;
  std::string known;
  for (const NamedPen& p : pens) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError("--pen: unknown pen '" + name + "' (" + known + "; or --pen-width MM)");
}

}  // namespace aisketch
