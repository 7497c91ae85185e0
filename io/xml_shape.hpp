// Counts the elements of an XML text and their deepest nesting without building a tree, so that a
// document too deep for the recursive XML reader, or too large, is refused before it is parsed.
#pragma once

#include <cstddef>
#include <string_view>

namespace aisketch {

struct XmlShape {
  std::size_t elements = 0;
  int max_depth = 0;
};

// Stops counting as soon as `depth_limit` or `element_limit` is passed (the returned shape then
// exceeds it). Malformed markup is left for the real parser to name; this scan never throws.
XmlShape measure_xml_shape(std::string_view text, int depth_limit, std::size_t element_limit);

}  // namespace aisketch
