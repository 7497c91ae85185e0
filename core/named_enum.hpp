// Mode enums by name. Every mode enum keeps its names in one vector in enum order and parses through
// parse_named, so every refusal reads the same: "<what> must be 'a', 'b' or 'c', not 'x'".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace aisketch {

// The names quoted and joined: "'a'", "'a' or 'b'", "'a', 'b' or 'c'".
inline std::string quoted_choices(const std::vector<std::string>& names) {
  std::string all;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) all += i + 1 == names.size() ? " or " : ", ";
    all.append("'").append(names[i]).append("'");
  }
  return all;
}

// The enum value whose name (names are in enum order) is `name`; throws Error naming `what` and the
// choices otherwise.
template <class E, class Error = std::invalid_argument>
E parse_named(const std::string& name, const std::vector<std::string>& names, const std::string& what) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return E(i);
  throw Error(
      std::string(what).append(" must be ").append(quoted_choices(names)).append(", not '").append(name).append("'"));
}

}  // namespace aisketch
