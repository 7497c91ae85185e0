#include "io/xml_shape.hpp"

namespace aisketch {

namespace {

// Position just past `terminator` at or after `from`, or the end of the text.
std::size_t skip_past(std::string_view text, std::size_t from, std::string_view terminator) {
  const std::size_t at = text.find(terminator, from);
  return at == std::string_view::npos ? text.size() : at + terminator.size();
}

// Position just past the '>' that ends markup opened before `from`, ignoring '>' inside quoted
// values and, with `subset` (a DOCTYPE), inside its bracketed internal subset; sets `self_closing`
// when the markup ends in "/>" (or runs off the end).
std::size_t skip_markup(std::string_view text, std::size_t from, bool subset, bool& self_closing) {
  int brackets = 0;
  char quote = '\0';
  for (std::size_t i = from; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = '\0';
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (subset && c == '[') {
      ++brackets;
    } else if (subset && c == ']') {
      --brackets;
    } else if (c == '>' && brackets <= 0) {
      self_closing = i > from && text[i - 1] == '/';
      return i + 1;
    }
  }
  self_closing = true;
  return text.size();
}

}  // namespace

XmlShape measure_xml_shape(std::string_view text, int depth_limit, std::size_t element_limit) {
  XmlShape shape;
  int depth = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('<', i);
    if (open == std::string_view::npos) break;
    const std::string_view rest = text.substr(open);
    if (rest.starts_with("<!--")) {
      i = skip_past(text, open + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      i = skip_past(text, open + 9, "]]>");
    } else if (rest.starts_with("<?")) {
      i = skip_past(text, open + 2, "?>");
    } else if (rest.starts_with("<!")) {
      bool ignored = false;
      i = skip_markup(text, open + 2, true, ignored);
    } else if (rest.starts_with("</")) {
      if (depth > 0) --depth;
      i = skip_past(text, open + 2, ">");
    } else {
      bool self_closing = false;
      i = skip_markup(text, open + 1, false, self_closing);
      ++shape.elements;
      if (!self_closing) {
        ++depth;
        if (depth > shape.max_depth) shape.max_depth = depth;
      } else if (depth + 1 > shape.max_depth) {
        shape.max_depth = depth + 1;
      }
      if (shape.max_depth > depth_limit || shape.elements > element_limit) return shape;
    }
  }
  return shape;
}

}  // namespace aisketch
