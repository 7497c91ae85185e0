// A string as one POSIX shell word: single-quoted, each ' written as '\''. For the commands the
// project runs through a shell (gnuplot, the tests' and benchmarks' child processes).
#pragma once

#include <string>

namespace aisketch {

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace aisketch
