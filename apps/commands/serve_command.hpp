// `aisketch serve`: the drawing station's web server, optionally with a robot terminal in-process.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {
void add_serve_command(CLI::App& app, int* exit_code);
}
