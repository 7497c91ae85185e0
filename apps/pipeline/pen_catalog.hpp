// The named pens a user can pick instead of a width (data/pens.json: fineliner, pen, marker, brush),
// validated on load. A pen is a width in mm: the robot profile's pen.width_mm is the default one.
#pragma once

#include <string>
#include <vector>

namespace aisketch {

struct NamedPen {
  std::string name;       // lower-case letters, digits and '-'
  double width_mm = 0.0;  // 0.2–5, as --pen-width
  std::string description;
};

// data_dir()/pens.json.
std::string pen_catalog_path();

// Throws ConfigError naming the file and the bad field (pens[2].width_mm: ...), or a repeated name.
std::vector<NamedPen> load_pen_catalog(const std::string& path);

// Throws InputError naming the known pens when `name` is none of them.
const NamedPen& find_pen(const std::vector<NamedPen>& pens, const std::string& name);

}  // namespace aisketch
