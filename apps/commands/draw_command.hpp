// `aisketch draw PHOTO -o DIR`: photo → sketch → plan → checked trajectory and G-code, in one go.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_draw_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
