// `aisketch terminal`: the robot-side process that takes chosen jobs from a station server and draws them.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {
void add_terminal_command(CLI::App& app, int* exit_code);
}
