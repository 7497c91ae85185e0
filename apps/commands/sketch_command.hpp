// `aisketch sketch PHOTO -o DIR [--alternatives N]`: the aligned photo, parsing mask, M′ and N candidate sketches.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_sketch_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
