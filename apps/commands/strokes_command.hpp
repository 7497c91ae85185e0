// `aisketch strokes SKETCH -o DIR`: the extracted strokes (SVG, JSON) and a fidelity overlay PNG.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_strokes_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
