// Runs the aisketch binary with arguments and captures its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_paths.hpp"
#include "core/shell_quote.hpp"

namespace aisketch::testing {

using aisketch::shell_quote;

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// env: NAME=VALUE settings for this run only; input: what the command reads on stdin (nothing: /dev/null).
inline CommandResult run_aisketch(const std::vector<std::string>& args, const std::vector<std::string>& env = {},
                                  const std::string* input = nullptr) {
  static int counter = 0;
  const auto base = std::filesystem::temp_directory_path() /
                    ("aisketch-run-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::string cmd = env.empty() ? "" : "env";
  // append(), not "literal" + std::string: GCC 12 warns falsely (-Wrestrict) about the latter inlined.
  for (const auto& e : env) cmd.append(" ").append(shell_quote(e));
  cmd.append(cmd.empty() ? "" : " ").append(shell_quote(aisketch_binary()));
  for (const auto& a : args) cmd.append(" ").append(shell_quote(a));
  const std::string in_file = input ? base.string() + ".in" : std::string("/dev/null");
  if (input) std::ofstream(in_file, std::ios::binary) << *input;
  cmd.append(" >")
      .append(shell_quote(base.string() + ".out"))
      .append(" 2>")
      .append(shell_quote(base.string() + ".err"))
      .append(" <")
      .append(shell_quote(in_file));
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  std::filesystem::remove(base.string() + ".out");
  std::filesystem::remove(base.string() + ".err");
  if (input) std::filesystem::remove(in_file);
  return r;
}

inline CommandResult run_aisketch_with_input(const std::vector<std::string>& args, const std::string& input,
                                             const std::vector<std::string>& env = {}) {
  return run_aisketch(args, env, &input);
}

}  // namespace aisketch::testing
